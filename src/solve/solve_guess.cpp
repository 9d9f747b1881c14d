#include "solve/solve_guess.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "solve/variable_lookup.hpp"

namespace musco {
namespace {

double midpoint(const Bounds& b) {
  const bool lo = std::isfinite(b.lower), hi = std::isfinite(b.upper);
  if (lo && hi) return 0.5 * (b.lower + b.upper);
  if (lo) return b.lower;
  if (hi) return b.upper;
  return 0.0;
}

bool isFixed(const std::optional<Bounds>& b) { return b && b->lower == b->upper; }

/// Linear interpolation of (t, y) at s, clamped to the end values outside.
double interpolate(const std::vector<double>& t, const Eigen::VectorXd& y, double s) {
  if (s <= t.front()) return y[0];
  if (s >= t.back()) return y[static_cast<Eigen::Index>(t.size()) - 1];
  const size_t i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin()) - 1;
  const double a = (s - t[i]) / (t[i + 1] - t[i]);
  return (1 - a) * y[static_cast<Eigen::Index>(i)] + a * y[static_cast<Eigen::Index>(i + 1)];
}

/// The G × n_z guess whose column of every state, control and algebraic variable is
/// fill(variable, s_k) at the normalised times s_k = (t_k − t_0)/(t_f − t_0); parameters are
/// parameter(variable) at every grid point.
template <class Fill, class Parameter>
Eigen::MatrixXd makeGuess(const OcpProblem& problem, const std::vector<double>& times, Fill fill,
                          Parameter parameter) {
  const int G = static_cast<int>(times.size());
  Eigen::MatrixXd Z(G, problem.numPointVariables());
  int col = 0;
  for (int kind = 0; kind < kNumVariableKinds; ++kind)
    for (const VariableInfo& v : problem.getVariables(static_cast<VariableKind>(kind))) {
      for (int k = 0; k < G; ++k)
        Z(k, col) = static_cast<VariableKind>(kind) == VariableKind::Parameter
                        ? parameter(v)
                        : fill(v, (times[k] - times.front()) / (times.back() - times.front()));
      ++col;
    }
  return Z;
}

}  // namespace

Eigen::MatrixXd calcBoundsGuess(const OcpProblem& problem, const std::vector<double>& times) {
  return makeGuess(
      problem, times,
      [](const VariableInfo& v, double s) {
        if (isFixed(v.initial) && isFixed(v.final))
          return v.initial->lower + s * (v.final->lower - v.initial->lower);
        return midpoint(v.bounds);
      },
      [](const VariableInfo& v) { return v.guess; });
}

Eigen::MatrixXd calcTableGuess(const OcpProblem& problem, const std::vector<double>& times,
                               const Table& table) {
  if (table.numRows() < 2)
    throw InputError(table.sourceFile, 0, "an initial guess needs at least 2 rows");
  const double T0 = table.time.front(), T1 = table.time.back();
  std::string name;
  Eigen::VectorXd y;
  return makeGuess(
      problem, times,
      [&](const VariableInfo& v, double s) {
        // A solution of the other dynamics mode has no accelerations, one without constraints
        // no multipliers or velocity corrections: those start at 0.
        const bool zeroIfMissing = algebraicRole(v.name) != AlgebraicRole::Other;
        if (!table.findColumn(v.name) && zeroIfMissing) return 0.0;
        if (v.name != name) {
          y = table.column(v.name);  // throws naming the file and the column
          name = v.name;
        }
        return interpolate(table.time, y, T0 + s * (T1 - T0));
      },
      [&](const VariableInfo& v) {  // a previous solution's parameter column, else the guess
        return table.findColumn(v.name) ? table.column(v.name)[0] : v.guess;
      });
}

}  // namespace musco

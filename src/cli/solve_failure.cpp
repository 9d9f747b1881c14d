#include "cli/solve_failure.hpp"

#include <fmt/format.h>

#include <limits>

#include "transcription/constraint_violations.hpp"
#include "transcription/variables_at_bounds.hpp"

namespace musco::cli {

std::string describeSolveFailure(const SolveResult& r, const SolveLimitNames& names,
                                 int maxIterations, double maxTime) {
  std::string text =
      fmt::format("the solve did not succeed ({}); the last iterate was written with success=false",
                  r.statusText);
  switch (r.status) {
    case SolveStatus::MaximumTime:
      text += fmt::format(
          "\nthe wall-clock time limit of {:g} s ({}) was reached after {} iterations "
          "(constraint violation {:.3g}); raise the limit, or start from a previous solution",
          maxTime, names.maxTime, r.iterations, r.primalInfeasibility);
      break;
    case SolveStatus::MaximumIterations:
      text += fmt::format(
          "\nthe iteration limit of {} ({}) was reached (constraint violation {:.3g}); raise "
          "the limit, or start from a better initial guess",
          maxIterations, names.maxIterations, r.primalInfeasibility);
      break;
    case SolveStatus::Infeasible:
      text += fmt::format(
          "\nIpopt found no point that meets the constraints within the bounds (constraint "
          "violation {:.3g}): check that the bounds, fixed values and constraints do not "
          "contradict each other",
          r.primalInfeasibility);
      break;
    case SolveStatus::RestorationFailed:
      text +=
          "\nIpopt's restoration phase could not reduce the constraint violation: the problem "
          "is probably infeasible near this iterate; check the bounds or try another initial "
          "guess";
      break;
    case SolveStatus::NumericalFailure:
      text +=
          "\na problem function returned NaN or Inf (or the step could not be computed): a "
          "degenerate state (e.g. a muscle or joint at a singular configuration) within the "
          "bounds; tighten the bounds or change the initial guess";
      break;
    default:
      break;
  }
  return text;
}

std::string describeViolatedConstraints(const Transcription& tr, const Eigen::VectorXd& x,
                                        double tolerance, const std::string& skip) {
  std::string text;
  int listed = 0;
  for (const ConstraintViolation& v :
       findConstraintViolations(tr, x, tolerance, tr.numConstraints())) {
    if (!skip.empty() && v.what.rfind(skip, 0) == 0) continue;
    if (++listed > 5) break;
    text += fmt::format("\n  {}: by up to {:.3g} at {} row(s), {:.4f}–{:.4f} s", v.what, v.worst,
                        v.rows, v.t0, v.t1);
  }
  return text.empty() ? text : "\nother constraints the last iterate violates most:" + text;
}

std::string describeVariablesAtBounds(const Transcription& tr, const Eigen::VectorXd& x,
                                      const std::string& suggestion) {
  constexpr size_t kListed = 8;
  const std::vector<VariableAtBound> groups =
      findVariablesAtBounds(tr, x, 1e-3, std::numeric_limits<int>::max());
  if (groups.empty()) return {};
  std::string text = "\nvariables the last iterate holds at a bound:";
  for (size_t i = 0; i < groups.size() && i < kListed; ++i) {
    const VariableAtBound& v = groups[i];
    text +=
        fmt::format("\n  {} at its {} bound {:g}: {} of {} grid points, {:.4f}–{:.4f} s", v.what,
                    v.upper ? "upper" : "lower", v.bound, v.points, v.gridPoints, v.t0, v.t1);
  }
  if (groups.size() > kListed) text += fmt::format("\n  and {} more", groups.size() - kListed);
  return text + "\n" + suggestion;
}

}  // namespace musco::cli

#include "dynamics/muscle_equilibrium_function.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>

#include "common/error.hpp"
#include "dynamics/finite_differences.hpp"

namespace musco {
namespace {

// The q/u–q/u second differences' relative step: the equilibrium's curvature length in q is
// ~1 cm where the tendon stiffens, so the dynamics' default 1e-4 leaves a truncation error of
// 1e-3 relative there; c is a force of at most ~Fmax, so rounding at 1e-5 stays ~1e-6.
constexpr double kSecondDifferenceStep = 1e-5;

// Position of (i, j), i ≥ j, of a 3×3 lower triangle in row-major order.
constexpr int lowerIndex(int i, int j) { return i * (i + 1) / 2 + j; }

}  // namespace

MuscleEquilibriumFunction::MuscleEquilibriumFunction(MultibodyEvaluator evaluator, int numInputs,
                                                     std::vector<int> tendonForceDerivatives)
    : OcpFunction("muscle-tendon equilibrium", numInputs,
                  static_cast<int>(tendonForceDerivatives.size())),
      evaluator_(std::move(evaluator)),
      pool_([this] {
        return makeEvaluatorWorkspace(evaluator_, this->numInputs(), this->numOutputs(),
                                      static_cast<int>(differenced_.size()));
      }) {
  const MuscleForces* muscles = evaluator_.muscles();
  if (!muscles) throw Error("muscle-tendon equilibrium: the evaluator has no muscles");
  for (int m = 0; m < muscles->numMuscles(); ++m) {
    const MuscleActuation& a = muscles->muscles()[m];
    if (a.normTendonForce < 0) continue;
    if (rows_.size() >= tendonForceDerivatives.size())
      throw Error("muscle-tendon equilibrium: fewer ζ columns than compliant muscles");
    const int zeta = tendonForceDerivatives[rows_.size()];
    if (zeta < 0 || zeta >= numInputs)
      throw Error("muscle-tendon equilibrium: a ζ column is out of range");
    rows_.push_back({m, {a.activation, a.normTendonForce, zeta}});
  }
  if (rows_.size() != tendonForceDerivatives.size())
    throw Error(fmt::format("muscle-tendon equilibrium: {} compliant muscles but {} ζ columns",
                            rows_.size(), tendonForceDerivatives.size()));
  const MultibodyColumns& mc = evaluator_.columns();
  differenced_ = mc.q;
  differenced_.insert(differenced_.end(), mc.u.begin(), mc.u.end());

  SparsityPattern jacobian, hessian;
  for (size_t r = 0; r < rows_.size(); ++r) {
    for (int c : differenced_) jacobian.push_back({static_cast<int>(r), c});
    for (int c : rows_[r].cols) jacobian.push_back({static_cast<int>(r), c});
  }
  // Pairs q/u × q/u: second differences of wᵀc (first in the pattern); none of the pairs with
  // q/u when the evaluator omits the differenced curvature.
  const bool omitted = evaluator_.differencedCurvature() == DifferencedCurvature::Omitted;
  std::map<std::pair<int, int>, int> entry;  // (row ≥ col) → hessian entry
  for (const SparsityEntry& e : denseLowerTriangle(omitted ? std::vector<int>{} : differenced_)) {
    entry[{e.row, e.col}] = static_cast<int>(hessian.size());
    hessian.push_back(e);
    differencedPairs_.push_back({e.row, e.col});
  }
  // Pairs q/u × a muscle variable: central differences along q/u of the exact gradient.
  mixedEntries_.resize(omitted ? 0 : differenced_.size());
  for (size_t d = 0; d < mixedEntries_.size(); ++d)
    for (const Row& row : rows_) {
      std::array<int, 3> slots;
      for (int i = 0; i < 3; ++i) {
        const int a = std::max(differenced_[d], row.cols[i]);
        const int b = std::min(differenced_[d], row.cols[i]);
        auto it = entry.find({a, b});
        if (it == entry.end()) {
          it = entry.emplace(std::make_pair(a, b), static_cast<int>(hessian.size())).first;
          hessian.push_back({a, b});
        }
        slots[i] = it->second;
      }
      mixedEntries_[d].push_back(slots);
    }
  for (const Row& row : rows_) {
    std::array<int, 6> slots;
    slots.fill(-1);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) {
        if (i == 0 && j == 0) continue;  // ∂²R/∂a² = 0
        const int a = std::max(row.cols[i], row.cols[j]), b = std::min(row.cols[i], row.cols[j]);
        auto it = entry.find({a, b});
        if (it == entry.end()) {
          it = entry.emplace(std::make_pair(a, b), static_cast<int>(hessian.size())).first;
          hessian.push_back({a, b});
        }
        slots[lowerIndex(i, j)] = it->second;
      }
    exactEntries_.push_back(slots);
  }
  setSparsity(std::move(jacobian), std::move(hessian));
}

std::string MuscleEquilibriumFunction::getOutputName(int i) const {
  return evaluator_.muscles()->muscles()[rows_[i].muscle].muscle.getName();
}

void MuscleEquilibriumFunction::evaluate(MultibodyEvaluator& e, const double* z,
                                         Eigen::VectorXd& c) const {
  e.setState(0.0, z, /*withMomentArms=*/false);
  const MuscleForces& muscles = *e.muscles();
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const DeGrooteFregly2016Muscle& muscle = muscles.muscles()[row.muscle].muscle;
    c[static_cast<Eigen::Index>(r)] =
        muscle.getMaxIsometricForce() *
        muscle.calcEquilibriumResidual(muscles.length(row.muscle), muscles.speed(row.muscle),
                                       z[row.cols[0]], z[row.cols[1]], z[row.cols[2]]);
  }
}

void MuscleEquilibriumFunction::calc(const PointContext&, const double* z, double* values) const {
  auto ws = pool_.acquire();
  evaluate(ws->evaluator, z, ws->y);
  std::copy(ws->y.data(), ws->y.data() + numOutputs(), values);
}

void MuscleEquilibriumFunction::calcJacobian(const PointContext&, const double* z,
                                             double* jacobian) const {
  auto ws = pool_.acquire();
  MultibodyEvaluator& e = ws->evaluator;
  std::copy(z, z + numInputs(), ws->z.begin());
  internal::centralDifferences(
      z, ws->z, differenced_, ws->plus, ws->minus,
      [&](const double* zz, Eigen::VectorXd& out) { evaluate(e, zz, out); }, ws->block);
  const size_t nd = differenced_.size();
  forEachRowPartials(
      e, z, [&](size_t r, double scale, const Eigen::Vector3d& gradient, const Eigen::Matrix3d&) {
        double* out = jacobian + r * (nd + 3);
        for (size_t d = 0; d < nd; ++d) out[d] = ws->block(static_cast<Eigen::Index>(r), d);
        for (int i = 0; i < 3; ++i) out[nd + i] = scale * gradient[i];
      });
}

void MuscleEquilibriumFunction::calcHessian(const PointContext&, const double* z,
                                            const double* weights, double* hessian) const {
  auto ws = pool_.acquire();
  MultibodyEvaluator& e = ws->evaluator;
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  std::copy(z, z + numInputs(), ws->z.begin());
  const Eigen::Map<const Eigen::VectorXd> w(weights, numOutputs());
  internal::secondDifferences(
      z, ws->z, differencedPairs_,
      [&](const double* zz) {
        evaluate(e, zz, ws->plus);
        return w.dot(ws->plus);
      },
      hessian, kSecondDifferenceStep);
  // Mixed pairs: (g(z + h e_d) − g(z − h e_d)) / 2h of each row's exact gradient g in (a, F̃T, ζ).
  for (size_t d = 0; d < mixedEntries_.size(); ++d) {
    const int col = differenced_[d];
    const double h = internal::differenceStep(z[col], internal::kFirstDerivativeStep);
    for (const double sign : {1.0, -1.0}) {
      ws->z[col] = z[col] + sign * h;
      forEachRowPartials(
          e, ws->z.data(),
          [&](size_t r, double scale, const Eigen::Vector3d& gradient, const Eigen::Matrix3d&) {
            for (int i = 0; i < 3; ++i)
              hessian[mixedEntries_[d][r][i]] += sign * weights[r] * scale * gradient[i] / (2 * h);
          });
    }
    ws->z[col] = z[col];
  }
  forEachRowPartials(
      e, z, [&](size_t r, double scale, const Eigen::Vector3d&, const Eigen::Matrix3d& block) {
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j <= i; ++j) {
            const int entry = exactEntries_[r][lowerIndex(i, j)];
            if (entry >= 0) hessian[entry] += weights[r] * scale * block(i, j);
          }
      });
}

template <typename Visit>
void MuscleEquilibriumFunction::forEachRowPartials(MultibodyEvaluator& e, const double* z,
                                                   Visit&& visit) const {
  e.setState(0.0, z, /*withMomentArms=*/false);
  const MuscleForces& muscles = *e.muscles();
  double residual;
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const DeGrooteFregly2016Muscle& muscle = muscles.muscles()[row.muscle].muscle;
    muscle.calcEquilibriumResidualWithPartials(
        muscles.length(row.muscle), muscles.speed(row.muscle), z[row.cols[0]], z[row.cols[1]],
        z[row.cols[2]], residual, gradient, hessian);
    visit(r, muscle.getMaxIsometricForce(), gradient, hessian);
  }
}

}  // namespace musco

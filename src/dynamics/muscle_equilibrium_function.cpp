#include "dynamics/muscle_equilibrium_function.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>

#include "common/error.hpp"
#include "dynamics/finite_differences.hpp"

namespace musco {
namespace {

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
  // Differenced pairs: q/u × q/u, and q/u × every muscle variable.
  std::vector<int> muscleCols;
  for (const Row& row : rows_) muscleCols.insert(muscleCols.end(), row.cols, row.cols + 3);
  std::sort(muscleCols.begin(), muscleCols.end());
  muscleCols.erase(std::unique(muscleCols.begin(), muscleCols.end()), muscleCols.end());
  std::vector<int> dense = differenced_;
  dense.insert(dense.end(), muscleCols.begin(), muscleCols.end());
  auto isDifferenced = [&](int c) {
    return std::find(differenced_.begin(), differenced_.end(), c) != differenced_.end();
  };
  std::map<std::pair<int, int>, int> entry;  // (row ≥ col) → hessian entry
  for (const SparsityEntry& e : denseLowerTriangle(dense)) {
    if (!isDifferenced(e.row) && !isDifferenced(e.col)) continue;
    entry[{e.row, e.col}] = static_cast<int>(hessian.size());
    hessian.push_back(e);
    differencedPairs_.push_back({e.row, e.col});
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
  e.setState(0.0, z, /*withMomentArms=*/false);
  const MuscleForces& muscles = *e.muscles();
  const size_t nd = differenced_.size();
  double residual;
  Eigen::Vector3d gradient;
  Eigen::Matrix3d hessian;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const DeGrooteFregly2016Muscle& muscle = muscles.muscles()[row.muscle].muscle;
    muscle.calcEquilibriumResidualWithPartials(
        muscles.length(row.muscle), muscles.speed(row.muscle), z[row.cols[0]], z[row.cols[1]],
        z[row.cols[2]], residual, gradient, hessian);
    double* out = jacobian + r * (nd + 3);
    for (size_t d = 0; d < nd; ++d) out[d] = ws->block(static_cast<Eigen::Index>(r), d);
    for (int i = 0; i < 3; ++i) out[nd + i] = muscle.getMaxIsometricForce() * gradient[i];
  }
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
      hessian);
  e.setState(0.0, z, /*withMomentArms=*/false);
  const MuscleForces& muscles = *e.muscles();
  double residual;
  Eigen::Vector3d gradient;
  Eigen::Matrix3d block;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const DeGrooteFregly2016Muscle& muscle = muscles.muscles()[row.muscle].muscle;
    muscle.calcEquilibriumResidualWithPartials(
        muscles.length(row.muscle), muscles.speed(row.muscle), z[row.cols[0]], z[row.cols[1]],
        z[row.cols[2]], residual, gradient, block);
    const double scale = weights[r] * muscle.getMaxIsometricForce();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) {
        const int e = exactEntries_[r][lowerIndex(i, j)];
        if (e >= 0) hessian[e] += scale * block(i, j);
      }
  }
}

}  // namespace musco

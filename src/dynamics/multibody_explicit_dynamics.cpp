#include "dynamics/multibody_explicit_dynamics.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "dynamics/finite_differences.hpp"
#include "ocp/sparsity.hpp"

namespace musco {

MultibodyExplicitDynamics::MultibodyExplicitDynamics(
    const SimbodyModel& model, std::vector<int> independent, const Eigen::VectorXd& lockedValues,
    int numInputs, MultibodyColumns columns, std::vector<CoordinateActuation> actuators,
    const AppliedLoads* loads, std::vector<BodyMassParameter> masses)
    : MultibodyExplicitDynamics(
          [&] {
            MultibodyEvaluator e(model, independent, lockedValues, numInputs, std::move(columns),
                                 std::move(actuators), loads);
            if (!masses.empty())
              e.setBodyMasses(std::make_shared<BodyMassParameters>(
                  model, e.forwardDynamics().independentCoordinates(), lockedValues, loads,
                  std::move(masses)));
            return e;
          }(),
          numInputs) {}

MultibodyExplicitDynamics::MultibodyExplicitDynamics(MultibodyEvaluator evaluator, int numInputs)
    : OcpFunction("multibody dynamics", numInputs, 2 * evaluator.numIndependent()),
      dependsOnTime_(evaluator.dependsOnTime()),
      n_(evaluator.numIndependent()),
      evaluator_(std::move(evaluator)) {
  const MultibodyColumns& c = evaluator_.columns();
  qdotRow_ = c.qdotRows;
  udotRow_ = c.udotRows;
  if (qdotRow_.empty() && udotRow_.empty())
    for (int i = 0; i < n_; ++i) {
      qdotRow_.push_back(i);
      udotRow_.push_back(n_ + i);
    }
  std::vector<int> all = qdotRow_;
  all.insert(all.end(), udotRow_.begin(), udotRow_.end());
  std::sort(all.begin(), all.end());
  for (int i = 0; i < 2 * n_; ++i)
    if (static_cast<int>(all.size()) != 2 * n_ || all[i] != i)
      throw Error("multibody dynamics: qdotRows and udotRows must hold every row 0..2n−1 once");
  differenced_ = c.q;
  differenced_.insert(differenced_.end(), c.u.begin(), c.u.end());
  std::vector<int> dense = differenced_;
  const std::vector<int>& controls = evaluator_.forceColumns();
  dense.insert(dense.end(), controls.begin(), controls.end());
  if (const BodyMassParameters* m = evaluator_.bodyMasses())
    for (const BodyMassParameter& p : m->parameters()) dense.push_back(p.column);

  SparsityPattern jacobian;
  for (int i = 0; i < n_; ++i) jacobian.push_back({qdotRow_[i], c.u[i]});
  for (int r = 0; r < n_; ++r)
    for (int col : dense) jacobian.push_back({udotRow_[r], col});
  auto isControl = [&](int col) {
    return std::find(controls.begin(), controls.end(), col) != controls.end();
  };
  SparsityPattern hessian;
  for (const SparsityEntry& e : denseLowerTriangle(dense)) {
    if (isControl(e.row) && isControl(e.col)) continue;  // u̇ is affine in the force columns
    hessian.push_back(e);
    hessianPairs_.push_back({e.row, e.col});
  }
  setSparsity(std::move(jacobian), std::move(hessian));
  udot_.resize(n_);
  weights_.resize(n_);
  plus_.resize(n_);
  minus_.resize(n_);
  block_.resize(n_, 2 * n_);
  z_.resize(numInputs);
}

std::string MultibodyExplicitDynamics::getOutputName(int i) const {
  for (int j = 0; j < n_; ++j) {
    if (qdotRow_[j] == i) return "qdot " + evaluator_.coordinateName(j);
    if (udotRow_[j] == i) return "udot " + evaluator_.coordinateName(j);
  }
  return OcpFunction::getOutputName(i);
}

void MultibodyExplicitDynamics::calcAccelerations(double t, const double* z,
                                                  Eigen::VectorXd& udot) const {
  evaluator_.setState(t, z);
  if (BodyMassParameters* m = evaluator_.bodyMasses())
    m->calcAccelerations(evaluator_.forwardDynamics(), z, evaluator_.calcAppliedForces(z), udot);
  else
    evaluator_.forwardDynamics().calcAccelerations(evaluator_.calcAppliedForces(z), udot);
}

void MultibodyExplicitDynamics::calc(const PointContext& ctx, const double* z,
                                     double* values) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (int i = 0; i < n_; ++i) values[qdotRow_[i]] = z[evaluator_.columns().u[i]];
  calcAccelerations(ctx.time, z, udot_);
  for (int i = 0; i < n_; ++i) values[udotRow_[i]] = udot_[i];
}

void MultibodyExplicitDynamics::calcJacobian(const PointContext& ctx, const double* z,
                                             double* jacobian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  BodyMassParameters* masses = evaluator_.bodyMasses();
  const int nf = static_cast<int>(evaluator_.forceColumns().size());
  const int nd = 2 * n_ + nf + (masses ? static_cast<int>(masses->parameters().size()) : 0);
  for (int i = 0; i < n_; ++i) jacobian[i] = 1.0;
  double* rows = jacobian + n_;  // u̇ row r, dense column d at rows[r·nd + d]
  std::copy(z, z + numInputs(), z_.begin());
  internal::centralDifferences(
      z, z_, differenced_, plus_, minus_,
      [&](const double* zz, Eigen::VectorXd& out) { calcAccelerations(ctx.time, zz, out); },
      block_);
  for (int r = 0; r < n_; ++r)
    for (int d = 0; d < 2 * n_; ++d) rows[r * nd + d] = block_(r, d);
  // Exact force columns: M_r⁻¹ ∂Q/∂z_c, at the unperturbed state.
  calcAccelerations(ctx.time, z, udot_);
  for (int k = 0; k < nf; ++k) {
    const Eigen::VectorXd& direction = evaluator_.calcForceDirection(k);
    if (masses)
      masses->solveMass(direction, minus_);
    else
      evaluator_.forwardDynamics().solveMass(direction, minus_);
    for (int r = 0; r < n_; ++r) rows[r * nd + 2 * n_ + k] = minus_[r];
  }
  if (!masses) return;
  // Mass columns: −M_r(m)⁻¹ d_p(u̇) at the point's accelerations.
  evaluator_.forwardDynamics().calcReducedInverseDynamics(udot_, plus_);
  for (size_t p = 0; p < masses->parameters().size(); ++p) {
    masses->solveMass(masses->calcDirection(static_cast<int>(p), udot_, plus_), minus_);
    for (int r = 0; r < n_; ++r) rows[r * nd + 2 * n_ + nf + static_cast<int>(p)] = -minus_[r];
  }
}

void MultibodyExplicitDynamics::calcHessian(const PointContext& ctx, const double* z,
                                            const double* weights, double* hessian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::copy(z, z + numInputs(), z_.begin());
  for (int i = 0; i < n_; ++i) weights_[i] = weights[udotRow_[i]];  // q̇ = u is linear
  const Eigen::VectorXd& w = weights_;
  internal::secondDifferences(
      z, z_, hessianPairs_,
      [&](const double* zz) {
        calcAccelerations(ctx.time, zz, plus_);
        return w.dot(plus_);
      },
      hessian);
}

}  // namespace musco

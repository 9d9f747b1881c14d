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
      evaluator_(std::move(evaluator)),
      pool_([this] {
        return makeEvaluatorWorkspace(evaluator_, this->numInputs(), n_, 2 * n_, 0, {n_});
      }) {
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
  auto isDifferenced = [&](int col) {
    return std::find(differenced_.begin(), differenced_.end(), col) != differenced_.end();
  };
  const bool omitted = evaluator_.differencedCurvature() == DifferencedCurvature::Omitted;
  SparsityPattern hessian;
  for (const SparsityEntry& e : denseLowerTriangle(dense)) {
    if (isControl(e.row) && isControl(e.col)) continue;  // u̇ is affine in the force columns
    if (omitted && (isDifferenced(e.row) || isDifferenced(e.col))) continue;
    hessian.push_back(e);
    hessianPairs_.push_back({e.row, e.col});
  }
  setSparsity(std::move(jacobian), std::move(hessian));
}

std::string MultibodyExplicitDynamics::getOutputName(int i) const {
  for (int j = 0; j < n_; ++j) {
    if (qdotRow_[j] == i) return "qdot " + evaluator_.coordinateName(j);
    if (udotRow_[j] == i) return "udot " + evaluator_.coordinateName(j);
  }
  return OcpFunction::getOutputName(i);
}

void MultibodyExplicitDynamics::calcAccelerations(MultibodyEvaluator& e, double t, const double* z,
                                                  Eigen::VectorXd& udot) const {
  e.setState(t, z);
  if (BodyMassParameters* m = e.bodyMasses())
    m->calcAccelerations(e.forwardDynamics(), z, e.calcAppliedForces(z), udot);
  else
    e.forwardDynamics().calcAccelerations(e.calcAppliedForces(z), udot);
}

void MultibodyExplicitDynamics::calc(const PointContext& ctx, const double* z,
                                     double* values) const {
  auto ws = pool_.acquire();
  for (int i = 0; i < n_; ++i) values[qdotRow_[i]] = z[evaluator_.columns().u[i]];
  calcAccelerations(ws->evaluator, ctx.time, z, ws->y);
  for (int i = 0; i < n_; ++i) values[udotRow_[i]] = ws->y[i];
}

void MultibodyExplicitDynamics::calcJacobian(const PointContext& ctx, const double* z,
                                             double* jacobian) const {
  auto ws = pool_.acquire();
  MultibodyEvaluator& e = ws->evaluator;
  Eigen::VectorXd &udot = ws->y, &plus = ws->plus, &minus = ws->minus;
  BodyMassParameters* masses = e.bodyMasses();
  const int nf = static_cast<int>(e.forceColumns().size());
  const int nd = 2 * n_ + nf + (masses ? static_cast<int>(masses->parameters().size()) : 0);
  for (int i = 0; i < n_; ++i) jacobian[i] = 1.0;
  double* rows = jacobian + n_;  // u̇ row r, dense column d at rows[r·nd + d]
  std::copy(z, z + numInputs(), ws->z.begin());
  if (masses) {
    internal::centralDifferences(
        z, ws->z, differenced_, plus, minus,
        [&](const double* zz, Eigen::VectorXd& out) { calcAccelerations(e, ctx.time, zz, out); },
        ws->block);
  } else {
    // u̇ solves r(z, u̇) = M_r u̇ + C_Iᵀτ_ID(q, u, ċ) − Q(z) = 0, so ∂u̇/∂z_c = −M_r⁻¹ ∂r/∂z_c
    // at the point's u̇ held fixed: one inverse dynamics per perturbed state instead of the
    // n_I + 1 that rebuilding M_r at every perturbed q costs (M_r is factorised at z only).
    calcAccelerations(e, ctx.time, z, udot);
    ForwardDynamics& fd = e.forwardDynamics();
    internal::centralDifferences(
        z, ws->z, differenced_, plus, minus,
        [&](const double* zz, Eigen::VectorXd& out) {
          e.setState(ctx.time, zz);
          fd.calcReducedInverseDynamics(udot, out);
          out -= e.calcAppliedForces(zz);
        },
        ws->block);
    for (int d = 0; d < 2 * n_; ++d) {
      plus = ws->block.col(d);
      fd.solveMass(plus, minus);
      ws->block.col(d) = -minus;
    }
  }
  for (int r = 0; r < n_; ++r)
    for (int d = 0; d < 2 * n_; ++d) rows[r * nd + d] = ws->block(r, d);
  // Exact force columns: M_r⁻¹ ∂Q/∂z_c, at the unperturbed state.
  calcAccelerations(e, ctx.time, z, udot);
  for (int k = 0; k < nf; ++k) {
    const Eigen::VectorXd& direction = e.calcForceDirection(k);
    if (masses)
      masses->solveMass(direction, minus);
    else
      e.forwardDynamics().solveMass(direction, minus);
    for (int r = 0; r < n_; ++r) rows[r * nd + 2 * n_ + k] = minus[r];
  }
  if (!masses) return;
  // Mass columns: −M_r(m)⁻¹ d_p(u̇) at the point's accelerations.
  e.forwardDynamics().calcReducedInverseDynamics(udot, plus);
  for (size_t p = 0; p < masses->parameters().size(); ++p) {
    masses->solveMass(masses->calcDirection(static_cast<int>(p), udot, plus), minus);
    for (int r = 0; r < n_; ++r) rows[r * nd + 2 * n_ + nf + static_cast<int>(p)] = -minus[r];
  }
}

void MultibodyExplicitDynamics::calcHessian(const PointContext& ctx, const double* z,
                                            const double* weights, double* hessian) const {
  auto ws = pool_.acquire();
  std::copy(z, z + numInputs(), ws->z.begin());
  Eigen::VectorXd& w = ws->scratch[0];
  for (int i = 0; i < n_; ++i) w[i] = weights[udotRow_[i]];  // q̇ = u is linear
  internal::secondDifferences(
      z, ws->z, hessianPairs_,
      [&](const double* zz) {
        calcAccelerations(ws->evaluator, ctx.time, zz, ws->plus);
        return w.dot(ws->plus);
      },
      hessian);
}

}  // namespace musco

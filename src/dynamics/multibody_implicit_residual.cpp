#include "dynamics/multibody_implicit_residual.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"
#include "dynamics/finite_differences.hpp"
#include "ocp/sparsity.hpp"

namespace musco {

MultibodyImplicitResidual::MultibodyImplicitResidual(
    const SimbodyModel& model, std::vector<int> independent, const Eigen::VectorXd& lockedValues,
    int numInputs, MultibodyColumns columns, std::vector<int> accelerations,
    std::vector<CoordinateActuation> actuators, const AppliedLoads* loads)
    : OcpFunction("multibody residual", numInputs, static_cast<int>(independent.size())),
      dependsOnTime_(loads != nullptr),
      n_(static_cast<int>(independent.size())),
      accelerations_(std::move(accelerations)),
      evaluator_(model, std::move(independent), lockedValues, numInputs, std::move(columns),
                 std::move(actuators), loads) {
  if (static_cast<int>(accelerations_.size()) != n_)
    throw Error(
        fmt::format("multibody residual: {} independent coordinates but {} "
                    "acceleration columns",
                    n_, accelerations_.size()));
  const MultibodyColumns& c = evaluator_.columns();
  differenced_ = c.q;
  differenced_.insert(differenced_.end(), c.u.begin(), c.u.end());
  std::vector<int> controls;
  for (const CoordinateActuation& a : evaluator_.actuators()) controls.push_back(a.column);
  std::vector<int> dense = differenced_;
  dense.insert(dense.end(), accelerations_.begin(), accelerations_.end());
  dense.insert(dense.end(), controls.begin(), controls.end());
  SparsityPattern jacobian;
  for (int r = 0; r < n_; ++r)
    for (int col : dense) jacobian.push_back({r, col});
  auto in = [](const std::vector<int>& set, int col) {
    return std::find(set.begin(), set.end(), col) != set.end();
  };
  auto vanishes = [&](int a, int b) {  // second derivatives that are exactly zero
    const bool affineA = in(accelerations_, a) || in(controls, a);
    const bool affineB = in(accelerations_, b) || in(controls, b);
    if (affineA && affineB) return true;                        // r is affine in (υ, x) jointly
    return (in(c.u, a) && affineB) || (in(c.u, b) && affineA);  // M_r and C_I depend on q only
  };
  SparsityPattern hessian;
  for (const SparsityEntry& e : denseLowerTriangle(dense)) {
    if (vanishes(e.row, e.col)) continue;
    hessian.push_back(e);
    hessianPairs_.push_back({e.row, e.col});
  }
  setSparsity(std::move(jacobian), std::move(hessian));
  r_.resize(n_);
  plus_.resize(n_);
  minus_.resize(n_);
  upsilon_.resize(n_);
  zero_ = Eigen::VectorXd::Zero(n_);
  column_.resize(n_);
  block_.resize(n_, 2 * n_);
  z_.resize(numInputs);
}

void MultibodyImplicitResidual::calcResidual(double t, const double* z, Eigen::VectorXd& r) const {
  evaluator_.setState(t, z);
  for (int i = 0; i < n_; ++i) upsilon_[i] = z[accelerations_[i]];
  evaluator_.forwardDynamics().calcReducedInverseDynamics(upsilon_, r);
  r -= evaluator_.calcAppliedForces(z);
}

void MultibodyImplicitResidual::calc(const PointContext& ctx, const double* z,
                                     double* values) const {
  std::lock_guard<std::mutex> lock(mutex_);
  calcResidual(ctx.time, z, r_);
  for (int i = 0; i < n_; ++i) values[i] = r_[i];
}

void MultibodyImplicitResidual::calcJacobian(const PointContext& ctx, const double* z,
                                             double* jacobian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const int na = static_cast<int>(evaluator_.actuators().size());
  const int nd = 3 * n_ + na;  // entries per row: q, u, υ, x
  std::copy(z, z + numInputs(), z_.begin());
  internal::centralDifferences(
      z, z_, differenced_, plus_, minus_,
      [&](const double* zz, Eigen::VectorXd& out) { calcResidual(ctx.time, zz, out); }, block_);
  for (int r = 0; r < n_; ++r)
    for (int d = 0; d < 2 * n_; ++d) jacobian[r * nd + d] = block_(r, d);
  // ∂r/∂υ_j = M_r e_j = r(υ = e_j) − r(υ = 0) of the affine inverse dynamics, at z's state.
  evaluator_.setState(ctx.time, z);
  ForwardDynamics& fd = evaluator_.forwardDynamics();
  fd.calcReducedInverseDynamics(zero_, r_);
  for (int j = 0; j < n_; ++j) {
    upsilon_.setZero();
    upsilon_[j] = 1.0;
    fd.calcReducedInverseDynamics(upsilon_, column_);
    for (int r = 0; r < n_; ++r) jacobian[r * nd + 2 * n_ + j] = column_[r] - r_[r];
  }
  for (int a = 0; a < na; ++a) {
    const Eigen::VectorXd& direction = evaluator_.calcActuatorDirection(a);
    for (int r = 0; r < n_; ++r) jacobian[r * nd + 3 * n_ + a] = -direction[r];
  }
}

void MultibodyImplicitResidual::calcHessian(const PointContext& ctx, const double* z,
                                            const double* weights, double* hessian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::copy(z, z + numInputs(), z_.begin());
  const Eigen::Map<const Eigen::VectorXd> w(weights, n_);
  internal::secondDifferences(
      z, z_, hessianPairs_,
      [&](const double* zz) {
        calcResidual(ctx.time, zz, plus_);
        return w.dot(plus_);
      },
      hessian);
}

}  // namespace musco

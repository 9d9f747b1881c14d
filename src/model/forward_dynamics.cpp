// ForwardDynamics: reduced (coupler-projected) equations of motion from inverse dynamics.
#include "model/forward_dynamics.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

ForwardDynamics::ForwardDynamics(const SimbodyModel& model, const AppliedLoads* loads,
                                 std::vector<int> independent, const Eigen::VectorXd& lockedValues)
    : model_(model),
      loads_(loads),
      independent_(std::move(independent)),
      locked_(lockedValues),
      ws_(model.makeWorkspace()) {
  const ModelSpec& spec = model.spec();
  const int n = model.numCoordinates();
  if (locked_.size() != n)
    throw Error(
        fmt::format("forward dynamics: {} locked values for {} coordinates", locked_.size(), n));
  std::vector<bool> dependent(n, false);
  for (const CouplerSpec& c : spec.couplers)
    if (c.enforced && c.dependentCoordinate >= 0) dependent[c.dependentCoordinate] = true;
  for (int k : independent_) {
    if (k < 0 || k >= n) throw Error("forward dynamics: coordinate index out of range");
    const CoordinateSpec& coord = spec.coordinates[k];
    if (coord.locked || dependent[k])
      throw Error(fmt::format("forward dynamics: coordinate '{}' is {}", coord.name,
                              coord.locked ? "locked" : "a coupler dependent"));
    const JointSpec::Type type = spec.joints.at(coord.joint).type;
    if (type == JointSpec::Type::Ball || type == JointSpec::Type::Free)
      throw Error(
          fmt::format("forward dynamics: coordinate '{}' belongs to a Ball or Free joint (q̇ ≠ u), "
                      "not supported",
                      coord.name));
  }
  q_ = locked_;
  u_ = Eigen::VectorXd::Zero(n);
}

void ForwardDynamics::setState(double t, const Eigen::Ref<const Eigen::VectorXd>& qI,
                               const Eigen::Ref<const Eigen::VectorXd>& uI) {
  const int nI = numIndependent();
  MUSCO_ASSERT(qI.size() == nI && uI.size() == nI);
  t_ = t;
  q_ = locked_;
  u_.setZero();
  for (int j = 0; j < nI; ++j) {
    q_[independent_[j]] = qI[j];
    u_[independent_[j]] = uI[j];
  }
  // The dependents' acceleration at u̇_I = 0 is the velocity-product term ċ.
  bias_ = Eigen::VectorXd::Zero(q_.size());
  model_.completeCoupledCoordinates(q_, &u_, &bias_);
  model_.setState(ws_, t, q_, u_);
  coupling_ = model_.kinematics(ws_).coordinateCoupling();
  couplingI_.resize(q_.size(), nI);
  for (int j = 0; j < nI; ++j) couplingI_.col(j) = coupling_.col(independent_[j]);
}

void ForwardDynamics::calcReducedInverseDynamics(const Eigen::Ref<const Eigen::VectorXd>& udotI,
                                                 Eigen::Ref<Eigen::VectorXd> out) {
  MUSCO_ASSERT(udotI.size() == numIndependent() && out.size() == numIndependent());
  udot_ = bias_ + couplingI_ * udotI;
  tau_ = model_.calcInverseDynamics(ws_, t_, q_, u_, udot_, loads_);
  out = couplingI_.transpose() * tau_;
}

Eigen::VectorXd ForwardDynamics::projectToIndependent(const Eigen::VectorXd& tau) const {
  return couplingI_.transpose() * tau;
}

void ForwardDynamics::calcAccelerations(const Eigen::Ref<const Eigen::VectorXd>& appliedForces,
                                        Eigen::Ref<Eigen::VectorXd> udotI) {
  const int nI = numIndependent();
  MUSCO_ASSERT(appliedForces.size() == nI && udotI.size() == nI);
  if (massQ_.size() != q_.size() || massQ_ != q_) {
    // At u = 0, without loads and at t = 0: M_r is then a function of q alone down to the last
    // bit. Built at the state's u, t and loads (which cancel only up to rounding), a cached M_r
    // would carry the bits of whichever state built it, and a workspace's history (which grid
    // points a thread evaluated before) would change the results.
    massReduced_.resize(nI, nI);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q_.size());
    tau0_ = model_.calcInverseDynamics(ws_, 0.0, q_, zero, zero, nullptr);
    for (int j = 0; j < nI; ++j) {
      udot_ = couplingI_.col(j);
      tau_ = model_.calcInverseDynamics(ws_, 0.0, q_, zero, udot_, nullptr);
      massReduced_.col(j) = couplingI_.transpose() * (tau_ - tau0_);
    }
    // Symmetric in exact arithmetic; symmetrize the round-off.
    massReduced_ = 0.5 * (massReduced_ + massReduced_.transpose()).eval();
    ldlt_.compute(massReduced_);
    massQ_.resize(0);
    if (ldlt_.info() != Eigen::Success) throw Error("forward dynamics: singular mass matrix");
    massQ_ = q_;
  }
  // Last, so that the workspace is realized at the state again (kinematics() stays valid).
  tau0_ = model_.calcInverseDynamics(ws_, t_, q_, u_, bias_, loads_);
  udotI = ldlt_.solve(appliedForces - couplingI_.transpose() * tau0_);
}

}  // namespace musco

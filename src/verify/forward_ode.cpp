// The forward simulation's ODE (forward_ode.hpp).
#include "verify/forward_ode.hpp"

#include <cmath>
#include <limits>

#include "io/model_spec.hpp"
#include "model/actuator_unit_forces.hpp"
#include "model/simbody_model.hpp"
#include "muscle/degroote_fregly_muscle.hpp"

namespace musco::internal {
namespace {

/// Forward-difference increment √ε·max(|y_j|, 1).
double step(double yj) {
  return std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(yj), 1.0);
}

}  // namespace

ForwardOde::ForwardOde(const ForwardProblem& p, const GridInterpolation& grid,
                       const ForwardOptions& options)
    : p_(p),
      grid_(grid),
      options_(options),
      dynamics_(*p.model, p.loads, p.coordinates, p.lockedValues),
      gws_(p.geometry ? p.geometry->makeWorkspace() : MuscleGeometry::Workspace{}) {
  const int M = static_cast<int>(p.muscles.size());
  E_ = dynamics_.numIndependent();
  n_ = 2 * E_;
  activationIndex_.assign(M, -1);
  tendonIndex_.assign(M, -1);
  for (int m = 0; m < M; ++m)
    if (p.muscles[m].activationIsState) activationIndex_[m] = n_++;
  for (int m = 0; m < M; ++m)
    if (p.muscles[m].tendonIsState) tendonIndex_[m] = n_++;
  if (p.geometry) {
    lengths_.resize(p.geometry->numMuscles());
    speeds_.resize(p.geometry->numMuscles());
  }
  for (const CoordinateLimitForceSpec& f : p.spec->limitForces)
    if (f.appliesForce) limits_.emplace_back(f, *p.spec);
}

void ForwardOde::gridState(int k, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                           Eigen::VectorXd& y) const {
  y.resize(n_);
  y.head(E_) = q;
  y.segment(E_, E_) = u;
  for (size_t m = 0; m < p_.muscles.size(); ++m) {
    if (activationIndex_[m] >= 0) y[activationIndex_[m]] = p_.activations(k, Eigen::Index(m));
    if (tendonIndex_[m] >= 0) y[tendonIndex_[m]] = p_.normTendonForces(k, Eigen::Index(m));
  }
}

Eigen::VectorXd ForwardOde::trackingForce(double t,
                                          const Eigen::Ref<const Eigen::VectorXd>& y) const {
  if (!options_.track) return Eigen::VectorXd::Zero(E_);
  p_.reference->calc(t, qRef_, uRef_);
  return options_.trackKp * (qRef_ - y.head(E_)) + options_.trackKd * (uRef_ - y.segment(E_, E_));
}

bool ForwardOde::calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                Eigen::Ref<Eigen::VectorXd> ydot) const {
  if (!y.allFinite()) return false;
  dynamics_.setState(t, y.head(E_), y.segment(E_, E_));
  // Moment arms depend on q only: a speed-only perturbation of the Jacobian reuses them.
  if (p_.geometry)
    p_.geometry->calcFrame(dynamics_.kinematics(), gws_, lengths_, speeds_,
                           keepMomentArms_ ? nullptr : &arms_);
  // Actuators (any type: a unit control's generalized force at this state) and the passive
  // CoordinateLimitForces, as in the inverse problem's precompute.
  const BodyKinematics& kin = dynamics_.kinematics();
  calcActuatorUnitForces(*p_.spec, p_.actuators, kin, unitForces_);
  tau_ = Eigen::VectorXd::Zero(p_.model->numCoordinates());
  for (size_t a = 0; a < p_.actuators.size(); ++a)
    tau_ += unitForces_.col(static_cast<Eigen::Index>(a)) *
            grid_.interpolateControl(p_.actuatorControls.col(Eigen::Index(a)), t);
  for (const CoordinateLimitForce& f : limits_) {
    const int k = f.getCoordinate();
    tau_[k] += f.calcGeneralizedForce(kin.coordinateValue(k), kin.coordinateSpeed(k));
  }
  applied_ = dynamics_.projectToIndependent(tau_);
  for (size_t m = 0; m < p_.muscles.size(); ++m) {
    const DeGrooteFregly2016Muscle& muscle = *p_.muscles[m].muscle;
    const int g = p_.muscles[m].geometryIndex;
    const auto [lMT, vMT, e, a, ia, ix] = musclePoint(int(m), t, y, lengths_, speeds_);
    if (ia >= 0) ydot[ia] = muscle.getActivationDynamics().calcDerivative(e, a);
    double force;
    if (ix >= 0) {
      const double x = y[ix];
      force = muscle.calcTendonForce(x);
      ydot[ix] = muscle.calcExplicitTendonDynamics(lMT, vMT, a, x).normTendonForceDerivative;
    } else {
      const RigidTendonForce f = muscle.calcRigidTendonForceCoefficients(lMT, vMT);
      force = f.slope * a + f.offset;
    }
    for (int e2 = 0; e2 < E_; ++e2)
      applied_[e2] += arms_(dynamics_.independentCoordinates()[e2], g) * force;
  }
  if (options_.track) applied_ += trackingForce(t, y);
  ydot.head(E_) = y.segment(E_, E_);
  dynamics_.calcAccelerations(applied_, ydot.segment(E_, E_));
  return ydot.allFinite();
}

bool ForwardOde::calcJacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                              Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  f0_.resize(n_);
  f1_.resize(n_);
  yp_ = y;
  auto perturbed = [&](int j, Eigen::Ref<Eigen::VectorXd> out) {
    yp_[j] = y[j] + step(y[j]);
    const bool ok = calcDerivative(t, yp_, out);
    ++fdEvaluations_;
    yp_[j] = y[j];
    return ok;
  };
  // q columns first, then the unperturbed point (its M_r and moment arms stay cached), then
  // the u columns, which change neither.
  for (int j = 0; j < E_; ++j)
    if (!perturbed(j, jacobian.col(j))) return false;
  if (!calcDerivative(t, y, f0_)) return false;
  ++fdEvaluations_;
  baseLengths_ = lengths_;
  baseSpeeds_ = speeds_;
  for (int j = 0; j < E_; ++j) jacobian.col(j) = (jacobian.col(j) - f0_) / step(y[j]);
  keepMomentArms_ = true;
  bool ok = true;
  for (int j = E_; ok && j < 2 * E_; ++j) {
    ok = perturbed(j, f1_);
    jacobian.col(j) = (f1_ - f0_) / step(y[j]);
  }
  keepMomentArms_ = false;
  if (!ok) return false;
  Eigen::VectorXd arm(E_);
  for (size_t m = 0; m < p_.muscles.size(); ++m) {
    const DeGrooteFregly2016Muscle& muscle = *p_.muscles[m].muscle;
    const int g = p_.muscles[m].geometryIndex;
    const auto [lMT, vMT, e, a, ia, ix] = musclePoint(int(m), t, y, baseLengths_, baseSpeeds_);
    for (int k = 0; k < E_; ++k) arm[k] = arms_(dynamics_.independentCoordinates()[k], g);
    const Eigen::VectorXd response = dynamics_.solveMass(arm);  // ∂u̇_I/∂F_T,m
    if (ia >= 0) {
      double value;
      Eigen::Vector2d gradient;
      Eigen::Matrix2d hessian;
      muscle.getActivationDynamics().calcDerivativeWithPartials(e, a, value, gradient, hessian);
      jacobian(ia, ia) = gradient[1];
    }
    if (ix >= 0) {
      const ExplicitTendonDynamics d = muscle.calcExplicitTendonDynamics(lMT, vMT, a, y[ix]);
      jacobian(ix, ix) = d.partialNormTendonForce;
      if (ia >= 0) jacobian(ix, ia) = d.partialActivation;
      jacobian.col(ix).segment(E_, E_) = response * muscle.getMaxIsometricForce();
    } else if (ia >= 0) {
      const RigidTendonForce f = muscle.calcRigidTendonForceCoefficients(lMT, vMT);
      jacobian.col(ia).segment(E_, E_) = response * f.slope;
    }
  }
  return true;
}

ForwardOde::MusclePoint ForwardOde::musclePoint(int m, double t,
                                                const Eigen::Ref<const Eigen::VectorXd>& y,
                                                const Eigen::VectorXd& lengths,
                                                const Eigen::VectorXd& speeds) const {
  const int g = p_.muscles[m].geometryIndex;
  const double e = grid_.interpolateControl(p_.excitations.col(m), t);
  const int ia = activationIndex_[m];
  return {lengths[g], speeds[g], e, ia >= 0 ? y[ia] : e, ia, tendonIndex_[m]};
}

}  // namespace musco::internal

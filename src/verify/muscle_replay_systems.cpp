#include "verify/muscle_replay_systems.hpp"

#include <cmath>

namespace musco::internal {
namespace {

// ∂f_act/∂a at (e(t), a).
double activationSlope(const MuscleReplayInputs& in, double t, double a) {
  double value;
  Eigen::Vector2d gradient;
  Eigen::Matrix2d hessian;
  in.muscle->getActivationDynamics().calcDerivativeWithPartials(in.calcExcitation(t), a, value,
                                                                gradient, hessian);
  return gradient[1];
}

}  // namespace

bool MuscleReplayOde::calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                     Eigen::Ref<Eigen::VectorXd> ydot) const {
  const double a = in_.activationOf(t, y);
  if (in_.hasActivationState)
    ydot[0] = in_.muscle->getActivationDynamics().calcDerivative(in_.calcExcitation(t), a);
  if (in_.hasTendonState) {
    const double x = y[in_.tendonIndex()];
    if (!(x > -dgf::kTendonC3)) return false;  // outside the tendon curve's domain
    const Eigen::Vector2d kin = in_.calcKinematics(t);
    ydot[in_.tendonIndex()] =
        in_.muscle->calcExplicitTendonDynamics(kin[0], kin[1], a, x).normTendonForceDerivative;
  }
  return true;
}

bool MuscleReplayOde::calcJacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                   Eigen::Ref<Eigen::MatrixXd> J) const {
  const double a = in_.activationOf(t, y);
  const int ia = in_.activationIndex(), ix = in_.tendonIndex();
  if (in_.hasActivationState) J(ia, ia) = activationSlope(in_, t, a);
  if (in_.hasTendonState) {
    const double x = y[ix];
    if (!(x > -dgf::kTendonC3)) return false;
    const Eigen::Vector2d kin = in_.calcKinematics(t);
    const ExplicitTendonDynamics d = in_.muscle->calcExplicitTendonDynamics(kin[0], kin[1], a, x);
    J(ix, ix) = d.partialNormTendonForce;
    if (ia >= 0) J(ix, ia) = d.partialActivation;
  }
  return true;
}

bool MuscleReplayDae::calcResidual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                   const Eigen::Ref<const Eigen::VectorXd>& ydot,
                                   Eigen::Ref<Eigen::VectorXd> r) const {
  const double a = in_.activationOf(t, y);
  if (in_.hasActivationState)
    r[0] = ydot[0] - in_.muscle->getActivationDynamics().calcDerivative(in_.calcExcitation(t), a);
  if (in_.hasTendonState) {
    const int ix = in_.tendonIndex();
    if (!(y[ix] > -dgf::kTendonC3)) return false;
    const Eigen::Vector2d kin = in_.calcKinematics(t);
    r[ix] = in_.muscle->calcEquilibriumResidual(kin[0], kin[1], a, y[ix], ydot[ix]);
  }
  return true;
}

bool MuscleReplayDae::calcJacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                                   const Eigen::Ref<const Eigen::VectorXd>& ydot,
                                   Eigen::Ref<Eigen::MatrixXd> J) const {
  const double a = in_.activationOf(t, y);
  const int ia = in_.activationIndex(), ix = in_.tendonIndex();
  if (in_.hasActivationState) J(ia, ia) = cj - activationSlope(in_, t, a);
  if (in_.hasTendonState) {
    if (!(y[ix] > -dgf::kTendonC3)) return false;
    const Eigen::Vector2d kin = in_.calcKinematics(t);
    double residual;
    Eigen::Vector3d gradient;  // (a, x, ζ)
    Eigen::Matrix3d hessian;
    in_.muscle->calcEquilibriumResidualWithPartials(kin[0], kin[1], a, y[ix], ydot[ix], residual,
                                                    gradient, hessian);
    J(ix, ix) = gradient[1] + cj * gradient[2];
    if (ia >= 0) J(ix, ia) = gradient[0];
  }
  return true;
}

Eigen::VectorXd MuscleReplayDae::calcConsistentDerivative(double t, const Eigen::VectorXd& y,
                                                          double guess) const {
  Eigen::VectorXd ydot = Eigen::VectorXd::Zero(in_.numStates());
  const double a = in_.activationOf(t, y);
  if (in_.hasActivationState)
    ydot[0] = in_.muscle->getActivationDynamics().calcDerivative(in_.calcExcitation(t), a);
  if (in_.hasTendonState) {
    const int ix = in_.tendonIndex();
    const Eigen::Vector2d kin = in_.calcKinematics(t);
    const ExplicitTendonDynamics d =
        in_.muscle->calcExplicitTendonDynamics(kin[0], kin[1], a, y[ix]);
    double zeta = d.velocityAtBound ? guess : d.normTendonForceDerivative;
    for (int iteration = 0; iteration < 50; ++iteration) {
      double residual;
      Eigen::Vector3d gradient;
      Eigen::Matrix3d hessian;
      in_.muscle->calcEquilibriumResidualWithPartials(kin[0], kin[1], a, y[ix], zeta, residual,
                                                      gradient, hessian);
      if (std::abs(residual) < 1e-14 || gradient[2] == 0) break;
      zeta -= residual / gradient[2];
    }
    ydot[ix] = zeta;
  }
  return ydot;
}

}  // namespace musco::internal

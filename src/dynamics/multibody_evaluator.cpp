#include "dynamics/multibody_evaluator.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "dynamics/body_mass_parameters.hpp"

namespace musco {

MultibodyEvaluator::MultibodyEvaluator(const SimbodyModel& model, std::vector<int> independent,
                                       const Eigen::VectorXd& lockedValues, int numInputs,
                                       MultibodyColumns columns,
                                       std::vector<CoordinateActuation> actuators,
                                       const AppliedLoads* loads,
                                       std::vector<PointOnLine> constraints)
    : model_(model),
      columns_(std::move(columns)),
      actuators_(std::move(actuators)),
      numInputs_(numInputs),
      n_(static_cast<int>(independent.size())) {
  if (static_cast<int>(columns_.q.size()) != n_ || static_cast<int>(columns_.u.size()) != n_)
    throw Error(
        fmt::format("multibody dynamics: {} independent coordinates but {} q and {} u "
                    "columns",
                    n_, columns_.q.size(), columns_.u.size()));
  for (const CoordinateActuation& a : actuators_)
    if (a.column < 0 || a.column >= numInputs || a.coordinate < 0 ||
        a.coordinate >= model.numCoordinates())
      throw Error("multibody dynamics: an actuator's column or coordinate is out of range");
  for (const CoordinateActuation& a : actuators_) forceColumns_.push_back(a.column);
  fd_ = std::make_unique<ForwardDynamics>(model, loads, std::move(independent), lockedValues);
  q_.resize(n_);
  u_.resize(n_);
  Q_.resize(n_);
  direction_.resize(n_);
  hasLoads_ = loads != nullptr;
  constraints_ = std::move(constraints);
  for (const PointOnLine& c : constraints_)
    if (c.body < 1 || c.body >= model.numBodies())
      throw Error("multibody dynamics: a constraint's body is out of range");
  numConstraintRows_ = musco::numConstraintRows(constraints_);
  phi_.resize(numConstraintRows_);
  bias_.resize(numConstraintRows_);
  G_.resize(numConstraintRows_, n_);
}

const Eigen::VectorXd& MultibodyEvaluator::calcConstraintErrors() {
  musco::calcConstraintErrors(constraints_, fd_->kinematics(), phi_);
  return phi_;
}

const Eigen::MatrixXd& MultibodyEvaluator::calcConstraintJacobian() {
  musco::calcConstraintJacobian(constraints_, fd_->kinematics(), fd_->independentCoupling(), G_);
  return G_;
}

const Eigen::VectorXd& MultibodyEvaluator::calcConstraintBias() {
  calcConstraintAccelerationBias(constraints_, fd_->kinematics(), fd_->dependentAccelerationBias(),
                                 bias_);
  return bias_;
}

const std::string& MultibodyEvaluator::coordinateName(int j) const {
  return model_.spec().coordinates[fd_->independentCoordinates()[j]].name;
}

MultibodyEvaluator MultibodyEvaluator::clone() const {
  MultibodyEvaluator e(model_, fd_->independentCoordinates(), fd_->lockedValues(), numInputs_,
                       columns_, actuators_, fd_->loads(), constraints_);
  if (muscles_) e.setMuscles(*geometry_, muscles_->muscles());
  if (masses_) e.setBodyMasses(masses_->clone());
  e.setDifferencedCurvature(curvature_);
  return e;
}

void MultibodyEvaluator::setMuscles(const MuscleGeometry& geometry,
                                    std::vector<MuscleActuation> muscles) {
  geometry_ = &geometry;
  muscles_ = std::make_unique<MuscleForces>(geometry, std::move(muscles), numInputs_);
  forceColumns_.resize(actuators_.size());
  for (int m = 0; m < muscles_->numMuscles(); ++m)
    forceColumns_.push_back(muscles_->linearColumn(m));
}

void MultibodyEvaluator::setState(double t, const double* z, bool withMomentArms) {
  for (int i = 0; i < n_; ++i) {
    q_[i] = z[columns_.q[i]];
    u_[i] = z[columns_.u[i]];
  }
  fd_->setState(t, q_, u_);
  if (muscles_) muscles_->setState(fd_->kinematics(), fd_->fullQ(), withMomentArms);
  if (masses_) masses_->setState(t, q_, u_);
}

const Eigen::VectorXd& MultibodyEvaluator::calcAppliedForces(const double* z) {
  Q_.setZero();
  for (size_t a = 0; a < actuators_.size(); ++a)
    Q_ += z[actuators_[a].column] * calcActuatorDirection(static_cast<int>(a));
  if (muscles_) muscles_->addGeneralizedForces(fd_->independentCoordinates(), z, Q_);
  return Q_;
}

const Eigen::VectorXd& MultibodyEvaluator::calcForceDirection(int k) {
  const int na = static_cast<int>(actuators_.size());
  if (k < na) return calcActuatorDirection(k);
  muscles_->calcDirection(k - na, fd_->independentCoordinates(), direction_);
  return direction_;
}

const Eigen::VectorXd& MultibodyEvaluator::calcActuatorDirection(int a) {
  // C_Iᵀ e_c is row c of C_I: no unit vector, no temporary.
  direction_.noalias() = actuators_[a].optimalForce *
                         fd_->independentCoupling().row(actuators_[a].coordinate).transpose();
  return direction_;
}

}  // namespace musco

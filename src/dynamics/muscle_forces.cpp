#include "dynamics/muscle_forces.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

MuscleForces::MuscleForces(const MuscleGeometry& geometry, std::vector<MuscleActuation> muscles,
                           int numInputs)
    : geometry_(geometry), muscles_(std::move(muscles)), workspace_(geometry.makeWorkspace()) {
  for (const MuscleActuation& m : muscles_) {
    if (m.geometry < 0 || m.geometry >= geometry.numMuscles())
      throw Error(fmt::format("muscle forces: muscle '{}' has no path (geometry index {})",
                              m.muscle.getName(), m.geometry));
    if (m.activation < 0 || m.activation >= numInputs || m.normTendonForce >= numInputs)
      throw Error(fmt::format("muscle forces: a column of muscle '{}' is out of range",
                              m.muscle.getName()));
    if (m.muscle.isTendonRigid() != (m.normTendonForce < 0))
      throw Error(fmt::format("muscle forces: muscle '{}' has {} tendon but {} tendon-force column",
                              m.muscle.getName(),
                              m.muscle.isTendonRigid() ? "a rigid" : "a compliant",
                              m.normTendonForce < 0 ? "no" : "a"));
  }
  lengths_.resize(geometry.numMuscles());
  speeds_.resize(geometry.numMuscles());
  arms_.resize(geometry.numCoordinates(), geometry.numMuscles());
}

int MuscleForces::linearColumn(int m) const {
  const MuscleActuation& a = muscles_[m];
  return a.normTendonForce >= 0 ? a.normTendonForce : a.activation;
}

void MuscleForces::setState(const BodyKinematics& kin, const Eigen::VectorXd& q,
                            bool withMomentArms) {
  const bool current = armsQ_.size() == q.size() && armsQ_ == q;
  const bool arms = withMomentArms && !current;
  geometry_.calcFrame(kin, workspace_, lengths_, speeds_, arms ? &arms_ : nullptr);
  if (arms) armsQ_ = q;
}

double MuscleForces::calcTendonForce(int m, const double* z) const {
  const MuscleActuation& a = muscles_[m];
  if (a.normTendonForce >= 0) return a.muscle.calcTendonForce(z[a.normTendonForce]);
  const RigidTendonForce f = a.muscle.calcRigidTendonForceCoefficients(length(m), speed(m));
  return f.slope * z[a.activation] + f.offset;
}

void MuscleForces::addGeneralizedForces(const std::vector<int>& independent, const double* z,
                                        Eigen::VectorXd& Q) const {
  for (int m = 0; m < numMuscles(); ++m) {
    const double force = calcTendonForce(m, z);
    const int g = muscles_[m].geometry;
    for (size_t i = 0; i < independent.size(); ++i)
      Q[static_cast<Eigen::Index>(i)] += arms_(independent[i], g) * force;
  }
}

void MuscleForces::calcDirection(int m, const std::vector<int>& independent,
                                 Eigen::VectorXd& out) const {
  const MuscleActuation& a = muscles_[m];
  const double gain = a.normTendonForce >= 0
                          ? a.muscle.getMaxIsometricForce()
                          : a.muscle.calcRigidTendonForceCoefficients(length(m), speed(m)).slope;
  const int g = a.geometry;
  for (size_t i = 0; i < independent.size(); ++i)
    out[static_cast<Eigen::Index>(i)] = arms_(independent[i], g) * gain;
}

}  // namespace musco

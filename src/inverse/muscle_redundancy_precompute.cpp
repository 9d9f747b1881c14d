#include "inverse/muscle_redundancy_precompute.hpp"

#include <cmath>

#include "common/error.hpp"
#include "model/actuator_unit_forces.hpp"
#include "model/applied_loads.hpp"
#include "model/coordinate_limit_force.hpp"
#include "model/geometry_batch.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"

namespace musco {

namespace {
constexpr double kMomentArmFloor = 1e-10;  // m (or dimensionless for translations)
}  // namespace

std::vector<int> balancedCoordinates(const ModelSpec& spec) {
  std::vector<bool> dependent(spec.coordinates.size(), false);
  for (const CouplerSpec& c : spec.couplers)
    if (c.enforced && c.dependentCoordinate >= 0) dependent[c.dependentCoordinate] = true;
  std::vector<int> balanced;
  for (size_t k = 0; k < spec.coordinates.size(); ++k)
    if (!spec.coordinates[k].locked && !dependent[k]) balanced.push_back(static_cast<int>(k));
  return balanced;
}

MuscleRedundancyData computeMuscleRedundancyData(
    const SimbodyModel& model, const PrescribedKinematics& kinematics, const AppliedLoads* loads,
    const MuscleGeometry& geometry, const std::vector<int>& muscles,
    const std::vector<int>& actuators, const std::vector<double>& times) {
  const ModelSpec& spec = model.spec();
  const int G = static_cast<int>(times.size());
  const int M = static_cast<int>(muscles.size());
  const int A = static_cast<int>(actuators.size());

  std::vector<CoordinateLimitForce> limits;
  for (const CoordinateLimitForceSpec& f : spec.limitForces)
    if (f.appliesForce) limits.emplace_back(f, spec);

  MuscleRedundancyData data;
  data.times = times;
  data.coordinateIndices = balancedCoordinates(spec);
  for (int k : data.coordinateIndices) data.coordinateNames.push_back(spec.coordinates[k].name);
  const int E = data.numCoordinates();
  data.netForces.resize(G, E);
  data.muscleLengths.resize(G, M);
  data.muscleSpeeds.resize(G, M);
  data.momentArms.assign(G, Eigen::MatrixXd::Zero(E, M));
  data.actuatorGains.assign(G, Eigen::MatrixXd::Zero(E, A));

  SimbodyModel::Workspace ws = model.makeWorkspace();
  MuscleGeometry::Workspace gws = geometry.makeWorkspace();
  Eigen::VectorXd q, u, udot, lengths(geometry.numMuscles()), speeds(geometry.numMuscles());
  Eigen::MatrixXd arms, unitForces;  // unitForces: generalized force per unit control, nc × A
  for (int k = 0; k < G; ++k) {
    kinematics.calc(times[k], q, u, udot);
    Eigen::VectorXd tau = model.calcInverseDynamics(ws, times[k], q, u, udot, loads);
    for (const CoordinateLimitForce& f : limits) {
      const int c = f.getCoordinate();
      tau[c] -= f.calcGeneralizedForce(q[c], u[c]);
    }
    const BodyKinematics& kin = model.kinematics(ws);
    calcActuatorUnitForces(spec, actuators, kin, unitForces);
    geometry.calcFrame(kin, gws, lengths, speeds, &arms);  // arms: nc × all muscles, projected
    const Eigen::MatrixXd coupling = kin.coordinateCoupling();
    const Eigen::VectorXd projected = coupling.transpose() * tau;
    const Eigen::MatrixXd gains = coupling.transpose() * unitForces;
    for (int e = 0; e < E; ++e) {
      const int c = data.coordinateIndices[e];
      data.netForces(k, e) = projected[c];
      for (int m = 0; m < M; ++m) {
        // Round-off floor: a muscle whose every path point moves rigidly with coordinate c
        // (a pelvis translation for a pelvis-to-femur muscle) has r = 0 exactly but computes
        // as ~1e-17. Left in, such entries make every force-balance row dense in the muscles
        // and the KKT factorization ~30 times slower (rajagopal80). 1e-10 m is 0.1 nm.
        const double r = arms(c, muscles[m]);
        data.momentArms[k](e, m) = std::abs(r) < kMomentArmFloor ? 0.0 : r;
      }
      for (int a = 0; a < A; ++a) data.actuatorGains[k](e, a) = gains(c, a);
    }
    for (int m = 0; m < M; ++m) {
      data.muscleLengths(k, m) = lengths[muscles[m]];
      data.muscleSpeeds(k, m) = speeds[muscles[m]];
    }
  }
  return data;
}

}  // namespace musco

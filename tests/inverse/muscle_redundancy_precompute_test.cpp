// The inverse problem's precompute (muscle_redundancy_precompute.hpp) with the non-muscle forces
// of OpenSim's static-optimization reference model (data/gait10dof18musc/reference/
// static_optimization/subject01_adjusted_spring.osim): PointActuators FX, FY and TorqueActuator
// MZ on the pelvis, CoordinateActuator reserves and the ankle CoordinateLimitForce
// (AnkleLimitSpringDamper). Checked against the same model with the limit force removed:
//   τ_net(with) − τ_net(without) = −τ_lim(q, u) on its coordinate, 0 elsewhere;
// and the actuator gains against the generalized forces of a unit control, projected.
#include "inverse/muscle_redundancy_precompute.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "io/external_loads.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/actuator_unit_forces.hpp"
#include "model/applied_loads.hpp"
#include "model/coordinate_limit_force.hpp"
#include "model/geometry_batch.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"

namespace musco {
namespace {

std::string dataPath(const std::string& file) {
  return std::string(MUSCO_SOURCE_DIR) + "/data/gait10dof18musc/reference/static_optimization/" +
         file;
}

struct Precomputed {
  ModelSpec spec;
  MuscleRedundancyData data;
};

Precomputed precompute(bool withLimitForce, const std::vector<double>& times) {
  Precomputed p;
  p.spec = readOsim(dataPath("subject01_adjusted_spring.osim"));
  if (!withLimitForce) p.spec.limitForces.clear();
  const SimbodyModel model(p.spec);
  const MuscleGeometry geometry(p.spec);
  const PrescribedKinematics kinematics(readTable(dataPath("walk_subject01_Kinematics_q.sto")),
                                        p.spec);
  const AppliedLoads loads(readExternalLoads(dataPath("externalForces.xml")), p.spec);
  std::vector<int> muscles, actuators;
  for (size_t m = 0; m < p.spec.muscles.size(); ++m) muscles.push_back(static_cast<int>(m));
  for (size_t a = 0; a < p.spec.actuators.size(); ++a) actuators.push_back(static_cast<int>(a));
  p.data =
      computeMuscleRedundancyData(model, kinematics, &loads, geometry, muscles, actuators, times);
  return p;
}

TEST(MuscleRedundancyPrecompute, LimitForcesAndPointAndTorqueActuatorsEnterTheBalance) {
  const std::vector<double> times = {0.5, 0.7, 0.9, 1.1, 1.3};
  const Precomputed with = precompute(true, times), without = precompute(false, times);
  ASSERT_EQ(with.spec.limitForces.size(), 1u);
  const CoordinateLimitForce limit(with.spec.limitForces[0], with.spec);
  const SimbodyModel model(with.spec);
  SimbodyModel::Workspace ws = model.makeWorkspace();
  const PrescribedKinematics kinematics(readTable(dataPath("walk_subject01_Kinematics_q.sto")),
                                        with.spec);
  std::vector<int> actuators;
  for (size_t a = 0; a < with.spec.actuators.size(); ++a) actuators.push_back(static_cast<int>(a));
  const int E = with.data.numCoordinates();
  double worstLimit = 0, peakLimit = 0, worstOther = 0, worstGain = 0;
  int pointOrTorque = 0;
  for (const ActuatorSpec& a : with.spec.actuators)
    pointOrTorque += a.type != ActuatorSpec::Type::Coordinate;
  EXPECT_EQ(pointOrTorque, 3);  // FX, FY, MZ
  for (size_t k = 0; k < times.size(); ++k) {
    Eigen::VectorXd q, u, udot;
    kinematics.calc(times[k], q, u, udot);
    model.setState(ws, times[k], q, u);
    const int c = limit.getCoordinate();
    const double tauLimit = limit.calcGeneralizedForce(q[c], u[c]);
    peakLimit = std::max(peakLimit, std::abs(tauLimit));
    for (int e = 0; e < E; ++e) {
      const double delta = with.data.netForces(k, e) - without.data.netForces(k, e);
      if (with.data.coordinateIndices[e] == c)
        worstLimit = std::max(worstLimit, std::abs(delta + tauLimit));
      else
        worstOther = std::max(worstOther, std::abs(delta));
    }
    Eigen::MatrixXd unit;
    calcActuatorUnitForces(with.spec, actuators, model.kinematics(ws), unit);
    const Eigen::MatrixXd projected = model.kinematics(ws).coordinateCoupling().transpose() * unit;
    for (int e = 0; e < E; ++e)
      for (Eigen::Index a = 0; a < unit.cols(); ++a)
        worstGain = std::max(worstGain, std::abs(with.data.actuatorGains[k](e, a) -
                                                 projected(with.data.coordinateIndices[e], a)));
  }
  std::cout << "limit force in τ_net: worst |Δτ_net + τ_lim| " << worstLimit
            << " N·m (peak |τ_lim| " << peakLimit << " N·m), other coordinates " << worstOther
            << "; actuator gains vs unit generalized forces " << worstGain << "\n";
  EXPECT_GT(peakLimit, 1.0);  // the spring is engaged at some of these times
  EXPECT_LT(worstLimit, 1e-9 * (1 + peakLimit));
  EXPECT_EQ(worstOther, 0.0);
  EXPECT_EQ(worstGain, 0.0);
}

}  // namespace
}  // namespace musco

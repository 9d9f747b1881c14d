// The inverse problem's precompute (muscle_redundancy_precompute.hpp) with the non-muscle forces
// of OpenSim's static-optimization reference model (data/gait10dof18musc/reference/
// static_optimization/subject01_adjusted_spring.osim): PointActuators FX, FY and TorqueActuator
// MZ on the pelvis, CoordinateActuator reserves and the ankle CoordinateLimitForce
// (AnkleLimitSpringDamper). Checked against the same model with the limit force removed:
//   τ_net(with) − τ_net(without) = −τ_lim(q, u) on its coordinate, 0 elsewhere;
// and the actuator gains against the virtual work of a unit control, computed here from body
// poses alone (not from model/actuator_unit_forces): moving the state by ε along coordinate
// c's coupling vector C_c, a unit control does work
//   CoordinateActuator on k:  F_opt C_kc
//   PointActuator:            F_opt d̂_G · dp_G/dε          (p fixed in its body)
//   TorqueActuator:           F_opt â_G · (ω_A − ω_B),  [ω]× = dR_G·/dε R_G·ᵀ
// per unit ε, with the derivatives by central differences of poseInGround (h = 1e-6).
#include "inverse/muscle_redundancy_precompute.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "io/external_loads.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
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

// The generalized force along coupling vector `direction` of a unit control of each actuator,
// from central differences of the body poses at q ± h·direction.
Eigen::VectorXd expectedGains(const ModelSpec& spec, const std::vector<int>& actuators,
                              const SimbodyModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& u, const Eigen::VectorXd& direction) {
  constexpr double h = 1e-6;
  SimbodyModel::Workspace ws = model.makeWorkspace();
  model.setState(ws, 0, q, u);
  std::vector<Eigen::Isometry3d> pose, plus, minus;
  for (int b = 0; b < model.numBodies(); ++b) pose.push_back(model.kinematics(ws).poseInGround(b));
  model.setState(ws, 0, q + h * direction, u);
  for (int b = 0; b < model.numBodies(); ++b) plus.push_back(model.kinematics(ws).poseInGround(b));
  model.setState(ws, 0, q - h * direction, u);
  for (int b = 0; b < model.numBodies(); ++b) minus.push_back(model.kinematics(ws).poseInGround(b));
  // ω of body b per unit ε, from [ω]× = Ṙ Rᵀ (a Vector3d, not an expression of a temporary).
  const auto angularRate = [&](int b) -> Eigen::Vector3d {
    const Eigen::Matrix3d W =
        (plus[b].linear() - minus[b].linear()) / (2 * h) * pose[b].linear().transpose();
    return Eigen::Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) / 2;
  };
  Eigen::VectorXd g(actuators.size());
  for (size_t i = 0; i < actuators.size(); ++i) {
    const ActuatorSpec& a = spec.actuators[actuators[i]];
    const Eigen::Vector3d d(a.direction[0], a.direction[1], a.direction[2]);
    const Eigen::Vector3d axis(a.axis[0], a.axis[1], a.axis[2]);
    switch (a.type) {
      case ActuatorSpec::Type::Coordinate:
        g[i] = a.optimalForce * direction[a.coordinate];
        break;
      case ActuatorSpec::Type::Point: {
        const Eigen::Vector3d given(a.point[0], a.point[1], a.point[2]);
        const Eigen::Vector3d inBody = a.pointIsGlobal ? pose[a.body].inverse() * given : given;
        const Eigen::Vector3d velocity = (plus[a.body] * inBody - minus[a.body] * inBody) / (2 * h);
        const Eigen::Vector3d dG =
            a.forceIsGlobal ? d.normalized() : pose[a.body].linear() * d.normalized();
        g[i] = a.optimalForce * dG.dot(velocity);
        break;
      }
      case ActuatorSpec::Type::Torque: {
        const Eigen::Vector3d aG =
            a.torqueIsGlobal ? axis.normalized() : pose[a.bodyA].linear() * axis.normalized();
        g[i] = a.optimalForce * aG.dot(angularRate(a.bodyA) - angularRate(a.bodyB));
        break;
      }
    }
  }
  return g;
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
    const Eigen::MatrixXd C = model.kinematics(ws).coordinateCoupling();
    for (int e = 0; e < E; ++e) {
      const int c = with.data.coordinateIndices[e];
      const Eigen::VectorXd gains = expectedGains(with.spec, actuators, model, q, u, C.col(c));
      for (Eigen::Index a = 0; a < gains.size(); ++a)
        worstGain = std::max(worstGain, std::abs(with.data.actuatorGains[k](e, a) - gains[a]) /
                                            (1 + std::abs(gains[a])));
    }
  }
  std::cout << "limit force in τ_net: worst |Δτ_net + τ_lim| " << worstLimit
            << " N·m (peak |τ_lim| " << peakLimit << " N·m), other coordinates " << worstOther
            << "; actuator gains vs virtual work, worst relative difference " << worstGain << "\n";
  EXPECT_GT(peakLimit, 1.0);  // the spring is engaged at some of these times
  EXPECT_LT(worstLimit, 1e-9 * (1 + peakLimit));
  EXPECT_EQ(worstOther, 0.0);
  EXPECT_LT(worstGain, 1e-8);
}

}  // namespace
}  // namespace musco

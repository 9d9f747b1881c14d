// Full forward dynamics (forward_simulation.hpp) on a closed-form check: a planar two-link
// pendulum (CustomJoints) with one CoordinateActuator per joint and no muscles, driven by the
// inverse-dynamics torques of a known trajectory, must reproduce that trajectory open loop
// (drift < 1e-3 rad over 1 s); with tracking gains the drift is smaller still and the PD force
// needed is tiny; a tampered torque drifts past 1° and the time is reported. ForwardDynamics'
// reduced accelerations match the closed-form double pendulum.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "../model/simbody_test_models.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/muscle_redundancy_precompute.hpp"
#include "io/table.hpp"
#include "model/forward_dynamics.hpp"
#include "model/geometry_batch.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"
#include "verify/forward_simulation.hpp"
#include "verify/inverse_forward_problem.hpp"

namespace musco {
namespace {

constexpr double kOptimalForce = 20.0;

Eigen::Vector2d trajectoryAt(double t) {
  return {0.3 * std::sin(2 * M_PI * 0.8 * t) + 0.2, 0.5 * std::sin(2 * M_PI * t + 0.3) + 0.6};
}

struct Case {
  std::unique_ptr<InverseCase> inverse;
  Eigen::MatrixXd trajectory;
};

Case makeTwoLinkCase() {
  Case out;
  out.inverse = std::make_unique<InverseCase>();
  InverseCase& c = *out.inverse;
  c.spec = test::TwoLink{}.spec(true);
  for (int k = 0; k < 2; ++k) {
    ActuatorSpec a;
    a.name = "act_" + c.spec.coordinates[k].name;
    a.type = ActuatorSpec::Type::Coordinate;
    a.optimalForce = kOptimalForce;
    a.coordinate = k;
    c.spec.actuators.push_back(a);
  }
  c.model = std::make_unique<SimbodyModel>(c.spec);
  Table table;
  table.labels = {"theta", "phi"};
  const int rows = 651;
  table.data.resize(rows, 2);
  for (int i = 0; i < rows; ++i) {
    table.time.push_back(-0.1 + 0.002 * i);
    table.data.row(i) = trajectoryAt(table.time.back()).transpose();
  }
  c.kinematics = std::make_unique<PrescribedKinematics>(table, c.spec);
  c.geometry = std::make_unique<MuscleGeometry>(c.spec);
  c.actuatorIndices = {0, 1};
  c.transcriptionOptions.scheme = Scheme::HermiteSimpson;
  c.transcriptionOptions.meshInterval = 0.01;
  c.t0 = 0;
  c.t1 = 1;
  const std::vector<double> times = gridTimes(c.transcriptionOptions, c.t0, c.t1);
  MuscleRedundancyData data =
      computeMuscleRedundancyData(*c.model, *c.kinematics, nullptr, *c.geometry, {}, {0, 1}, times);
  const Eigen::MatrixXd net = data.netForces;
  std::vector<ActuatorControl> actuators{{"act_theta"}, {"act_phi"}};
  c.problem = std::make_unique<MuscleRedundancyProblem>(std::vector<DeGrooteFregly2016Muscle>{},
                                                        actuators, std::move(data));
  const MuscleLayout& layout = c.problem->getLayout();
  out.trajectory =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(times.size()), layout.numPointVariables());
  for (int a = 0; a < 2; ++a)
    out.trajectory.col(layout.actuatorColumns[a]) = net.col(a) / kOptimalForce;
  return out;
}

TEST(ForwardSimulation, TwoLinkReproducesItsInverseDynamicsTrajectory) {
  const Case c = makeTwoLinkCase();
  const ForwardReport open = simulateForward(makeInverseForwardProblem(*c.inverse, c.trajectory));
  std::cout << formatSummary(open);
  ASSERT_TRUE(open.succeeded()) << open.failure;
  const double worst = open.driftMax.maxCoeff();
  std::cout << "two-link open-loop max drift over 1 s: " << worst << " rad, "
            << open.statistics.steps << " steps, " << open.statistics.functionEvaluations
            << " f evaluations + " << open.statistics.finiteDifferenceEvaluations
            << " for Jacobians\n";
  EXPECT_LT(worst, 1e-3);
  std::cout << "forward model vs force balance: " << open.balanceResidualMax.maxCoeff() << " N·m\n";
  EXPECT_LT(open.balanceResidualMax.maxCoeff(), 1e-9);
  EXPECT_TRUE(std::isnan(open.driftTimeExceeding[0]));
  EXPECT_EQ(open.drift.rows(), static_cast<Eigen::Index>(open.times.size()));

  ForwardOptions options;
  options.track = true;
  options.trackKp = 1000;
  options.trackKd = 100;
  const ForwardReport tracked =
      simulateForward(makeInverseForwardProblem(*c.inverse, c.trajectory), options);
  std::cout << formatSummary(tracked);
  ASSERT_TRUE(tracked.succeeded()) << tracked.failure;
  EXPECT_LE(tracked.driftMax.maxCoeff(), worst + 1e-9);
  // The solution is exact: the correction it needs is a tiny fraction of the torques.
  EXPECT_LT(tracked.trackingForceMax.maxCoeff(), 0.01);
  const std::string json = toJson(tracked);
  for (const char* key : {"drift_end", "drift_time_exceeding_threshold", "drift_rms", "track_gains",
                          "tracking_force_rms", "tracking_force_max", "statistics"})
    EXPECT_NE(json.find(std::string("\"") + key + "\""), std::string::npos) << key;
}

TEST(ForwardSimulation, TamperedTorqueDriftsAndIsTimed) {
  Case c = makeTwoLinkCase();
  c.trajectory.col(c.inverse->problem->getLayout().actuatorColumns[1]).array() += 0.05;  // +1 N·m
  const ForwardReport r = simulateForward(makeInverseForwardProblem(*c.inverse, c.trajectory));
  std::cout << formatSummary(r);
  ASSERT_TRUE(r.succeeded()) << r.failure;
  EXPECT_GT(r.driftMax[1], 0.0175);
  EXPECT_NEAR(r.balanceResidualMax[1], 0.05 * kOptimalForce, 1e-9);  // the tamper, in N·m
  EXPECT_LT(r.balanceResidualMax[0], 1e-9);
  EXPECT_FALSE(std::isnan(r.driftTimeExceeding[1]));
  EXPECT_GT(r.driftTimeExceeding[1], 0.0);
}

TEST(ForwardDynamics, ReducedAccelerationsMatchTheClosedForm) {
  const test::TwoLink link;
  const ModelSpec spec = link.spec(true);
  const SimbodyModel model(spec);
  ForwardDynamics fd(model, nullptr, {0, 1}, Eigen::VectorXd::Zero(2));
  const Eigen::Vector2d q(0.3, -0.7), u(1.1, -0.4), udot(2.0, -3.0);
  const Eigen::Vector2d tau = link.inverseDynamics(q, u, udot);
  fd.setState(0, q, u);
  Eigen::VectorXd computed(2);
  fd.calcAccelerations(tau, computed);
  EXPECT_NEAR(computed[0], udot[0], 1e-9);
  EXPECT_NEAR(computed[1], udot[1], 1e-9);
}

// φ = s·(c2 θ² + c1 θ + c0) coupled to θ: one degree of freedom. The projected equation
// C_θᵀ τ(q, u, u̇) = Q with u̇_φ = s·(f'·θ̈ + f''·θ̇²) is affine in θ̈; solving it with the closed-form
// τ must give ForwardDynamics' acceleration (checks the coupling column and the ċ term).
TEST(ForwardDynamics, CoupledCoordinateFollowsItsCoupler) {
  const test::TwoLink link;
  ModelSpec spec = link.spec(true);
  CouplerSpec coupler;
  coupler.name = "phi_follows_theta";
  coupler.independentCoordinates = {0};
  coupler.dependentCoordinate = 1;
  coupler.scaleFactor = 0.8;
  coupler.function.type = FunctionSpec::Type::Polynomial;
  coupler.function.coefficients = {0.9, -0.4, 0.2};
  spec.couplers = {coupler};
  const SimbodyModel model(spec);
  ForwardDynamics fd(model, nullptr, {0}, Eigen::VectorXd::Zero(2));
  const double theta = 0.35, thetaDot = -1.3, Q = 2.5;
  const double f = 0.9 * theta * theta - 0.4 * theta + 0.2, fp = 1.8 * theta - 0.4, fpp = 1.8;
  const double s = coupler.scaleFactor;
  const Eigen::Vector2d q(theta, s * f), u(thetaDot, s * fp * thetaDot);
  auto projected = [&](double thetaDDot) {
    const Eigen::Vector2d udot(thetaDDot, s * (fp * thetaDDot + fpp * thetaDot * thetaDot));
    const Eigen::Vector2d tau = link.inverseDynamics(q, u, udot);
    return tau[0] + s * fp * tau[1];
  };
  const double b = projected(0), a = projected(1) - b, expected = (Q - b) / a;
  fd.setState(0, Eigen::VectorXd::Constant(1, theta), Eigen::VectorXd::Constant(1, thetaDot));
  EXPECT_NEAR(fd.fullQ()[1], s * f, 1e-14);
  EXPECT_NEAR(fd.fullU()[1], s * fp * thetaDot, 1e-14);
  Eigen::VectorXd computed(1);
  fd.calcAccelerations(Eigen::VectorXd::Constant(1, Q), computed);
  EXPECT_NEAR(computed[0], expected, 1e-9 * std::max(1.0, std::abs(expected)));
}

}  // namespace
}  // namespace musco

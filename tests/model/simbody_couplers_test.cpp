// Coordinate couplers: q_d = s·f(q_i) with a SimmSpline f; u_d and u̇_d against finite
// differences of q_d(t) along a trajectory q_i(t); the coupling matrix against s·f'.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "model/coupled_coordinates.hpp"
#include "model/simbody_model.hpp"
#include "simbody_test_models.hpp"

namespace musco {
namespace {

ModelSpec coupledTwoLink() {
  ModelSpec spec = test::TwoLink().spec(true);
  spec.coordinates[1].motionType = CoordinateSpec::MotionType::Coupled;
  CouplerSpec c;
  c.name = "elbow_follows_shoulder";
  c.independentCoordinates = {0};
  c.dependentCoordinate = 1;
  c.scaleFactor = 0.7;
  c.function.type = FunctionSpec::Type::SimmSpline;
  c.function.x = {-1.0, -0.3, 0.2, 0.9, 1.5};
  c.function.y = {0.4, -0.1, 0.3, 1.2, 0.8};
  spec.couplers = {c};
  return spec;
}

struct Trajectory {
  Eigen::VectorXd q, u, udot;
};

Trajectory at(const SimbodyModel& model, double t) {
  Trajectory s{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2)};
  s.q[0] = 0.8 * std::sin(1.7 * t);
  s.u[0] = 0.8 * 1.7 * std::cos(1.7 * t);
  s.udot[0] = -0.8 * 1.7 * 1.7 * std::sin(1.7 * t);
  s.q[1] = s.u[1] = s.udot[1] = 123.0;  // overwritten
  model.completeCoupledCoordinates(s.q, &s.u, &s.udot);
  return s;
}

TEST(Couplers, DependentSpeedAndAccelerationMatchFiniteDifferences) {
  const SimbodyModel model(coupledTwoLink());
  const double h = 1e-5;
  for (double t : {0.1, 0.6, 1.3, 2.2}) {
    const Trajectory s = at(model, t), p = at(model, t + h), m = at(model, t - h);
    const double fdU = (p.q[1] - m.q[1]) / (2 * h);
    const double fdA = (p.u[1] - m.u[1]) / (2 * h);
    EXPECT_NEAR(s.u[1], fdU, 1e-8 * (1 + std::abs(fdU))) << "t " << t;
    EXPECT_NEAR(s.udot[1], fdA, 1e-6 * (1 + std::abs(fdA))) << "t " << t;
    EXPECT_NE(s.q[1], 123.0);
  }
}

TEST(Couplers, CouplingMatrixHoldsTheCouplerSlope) {
  const SimbodyModel model(coupledTwoLink());
  auto ws = model.makeWorkspace();
  Eigen::VectorXd q(2), u = Eigen::VectorXd::Zero(2);
  q << 0.35, 0.0;
  model.completeCoupledCoordinates(q, nullptr, nullptr);
  model.setState(ws, 0.0, q, u);
  const Eigen::MatrixXd C = model.kinematics(ws).coordinateCoupling();
  const double h = 1e-6;
  Eigen::VectorXd qp = q, qm = q;
  qp[0] += h;
  qm[0] -= h;
  model.completeCoupledCoordinates(qp, nullptr, nullptr);
  model.completeCoupledCoordinates(qm, nullptr, nullptr);
  const double slope = (qp[1] - qm[1]) / (2 * h);
  EXPECT_DOUBLE_EQ(C(0, 0), 1.0);
  EXPECT_NEAR(C(1, 0), slope, 1e-8);
  EXPECT_DOUBLE_EQ(C(1, 1), 1.0);
  EXPECT_NEAR(C(0, 1), 1.0 / slope, 1e-6);
}

TEST(Couplers, IdIgnoresTheConstraint) {
  // Each coordinate keeps its own residual: the two-link closed form with the coupled values.
  const test::TwoLink two;
  const SimbodyModel model(coupledTwoLink());
  auto ws = model.makeWorkspace();
  const Trajectory s = at(model, 0.9);
  const Eigen::VectorXd tau = model.calcInverseDynamics(ws, 0.9, s.q, s.u, s.udot, nullptr);
  const Eigen::Vector2d expected = two.inverseDynamics(s.q, s.u, s.udot);
  EXPECT_NEAR((tau - expected).norm(), 0.0, 1e-12 * expected.norm());
}

TEST(Couplers, TwoIndependentCoordinatesAreRejected) {
  ModelSpec spec = coupledTwoLink();
  spec.couplers[0].independentCoordinates = {0, 1};
  try {
    SimbodyModel model(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elbow_follows_shoulder"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("exactly one independent coordinate"), std::string::npos);
  }
}

}  // namespace
}  // namespace musco

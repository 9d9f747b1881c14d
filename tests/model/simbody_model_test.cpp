// SimbodyModel: inverse dynamics against closed forms, joint types against each other, body
// kinematics (poses, station Jacobians against finite differences).
#include "model/simbody_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "simbody_test_models.hpp"

namespace musco {
namespace {

using test::TwoLink;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

TEST(SimbodyModel, PendulumInverseDynamicsIsClosedForm) {
  const double m = 3.0, l = 0.8, g = 9.81;
  for (bool custom : {false, true}) {
    SimbodyModel model(test::pendulum(m, l, g, custom));
    auto ws = model.makeWorkspace();
    ASSERT_EQ(model.numCoordinates(), 1);
    for (double theta : {0.0, 0.3, -1.2, 2.5}) {
      const double u = 1.7, a = -0.9;
      const Eigen::VectorXd tau =
          model.calcInverseDynamics(ws, 0.0, vec({theta}), vec({u}), vec({a}), nullptr);
      const double expected = m * l * l * a + m * g * l * std::sin(theta);
      EXPECT_NEAR(tau[0], expected, 1e-12 * (1 + std::abs(expected)))
          << (custom ? "CustomJoint" : "PinJoint") << " theta " << theta;
    }
  }
}

TEST(SimbodyModel, TwoLinkInverseDynamicsIsClosedForm) {
  const TwoLink two;
  for (bool custom : {false, true}) {
    SimbodyModel model(two.spec(custom));
    auto ws = model.makeWorkspace();
    const Eigen::Vector2d q(0.4, -0.7), u(1.3, -2.1), a(0.5, 3.2);
    const Eigen::VectorXd tau = model.calcInverseDynamics(ws, 0.0, q, u, a, nullptr);
    const Eigen::Vector2d expected = two.inverseDynamics(q, u, a);
    EXPECT_NEAR((tau - expected).norm(), 0.0, 1e-12 * expected.norm()) << tau.transpose();
  }
}

TEST(SimbodyModel, PoseAndStationJacobianMatchFiniteDifferences) {
  const TwoLink two;
  SimbodyModel model(two.spec(true));
  auto ws = model.makeWorkspace();
  const Eigen::Vector2d q(0.4, -0.7), u(0.0, 0.0);
  model.setState(ws, 0.0, q, u);
  const BodyKinematics& kin = model.kinematics(ws);
  EXPECT_EQ(kin.numCoordinates(), 2);
  EXPECT_DOUBLE_EQ(kin.coordinateValue(1), -0.7);
  const Eigen::Vector3d tip(0, -two.l2, 0);
  const Eigen::Vector3d pTip = kin.poseInGround(2) * tip;
  const Eigen::Vector3d expected(two.l1 * std::sin(q[0]) + two.l2 * std::sin(q[0] + q[1]),
                                 -two.l1 * std::cos(q[0]) - two.l2 * std::cos(q[0] + q[1]), 0);
  EXPECT_NEAR((pTip - expected).norm(), 0.0, 1e-14);
  const Eigen::Matrix3Xd J = kin.stationJacobian(2, tip);
  const double h = 1e-6;
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector2d qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    model.setState(ws, 0.0, qp, u);
    const Eigen::Vector3d pp = model.kinematics(ws).poseInGround(2) * tip;
    model.setState(ws, 0.0, qm, u);
    const Eigen::Vector3d pm = model.kinematics(ws).poseInGround(2) * tip;
    EXPECT_NEAR((J.col(k) - (pp - pm) / (2 * h)).norm(), 0.0, 1e-8) << "coordinate " << k;
  }
  EXPECT_TRUE(kin.poseInGround(0).isApprox(Eigen::Isometry3d::Identity()));
}

TEST(SimbodyModel, OffsetFramesRotateTheJointAxis) {
  // The parent offset Rx(90°) turns the pin axis (F's z) into ground −y, parallel to gravity:
  // gravity then exerts no moment about the pin at any angle (without the offset: m·g·l·sin θ).
  ModelSpec spec = test::pendulum(2.0, 0.5, 9.81, false);
  spec.joints[0].parentOffset.orientation = {M_PI / 2, 0, 0};
  SimbodyModel model(spec);
  auto ws = model.makeWorkspace();
  const Eigen::VectorXd tau =
      model.calcInverseDynamics(ws, 0, vec({0.3}), vec({0}), vec({0}), nullptr);
  EXPECT_NEAR(tau[0], 0.0, 1e-12);
}

TEST(SimbodyModel, DependentCustomAxesAreReplaced) {
  // rotation2 and rotation3 both about Z (constant 0): OpenSim replaces them by cross products;
  // the joint must still behave as the pin.
  ModelSpec spec = test::pendulum(3.0, 0.8, 9.81, true);
  spec.joints[0].spatialTransform[1].axis = {0, 0, 1};
  spec.joints[0].spatialTransform[2].axis = {0, 0, 1};
  SimbodyModel model(spec);
  auto ws = model.makeWorkspace();
  const Eigen::VectorXd tau =
      model.calcInverseDynamics(ws, 0, vec({0.4}), vec({0.2}), vec({1.1}), nullptr);
  EXPECT_NEAR(tau[0], 3.0 * 0.64 * 1.1 + 3.0 * 9.81 * 0.8 * std::sin(0.4), 1e-12);
}

TEST(SimbodyModel, BadTopologyNamesTheJoint) {
  ModelSpec spec = TwoLink().spec(false);
  spec.joints[1].childBody = 1;
  try {
    SimbodyModel model(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'elbow'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("already has a parent joint"), std::string::npos);
  }
  ModelSpec wrongCount = TwoLink().spec(false);
  wrongCount.joints[1].coordinates = {};
  EXPECT_THROW(SimbodyModel{wrongCount}, InputError);
}

}  // namespace
}  // namespace musco

// AppliedLoads: external forces on the pendulum against the closed form
//   τ = m·l²·θ̈ + m·g·l·sin θ − l·cos θ·F_x(t)   (horizontal force F_x at the bob),
// with the point expressed in the body or in ground, the force expressed in ground or in a
// rotated body frame, and a free torque.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "model/applied_loads.hpp"
#include "model/simbody_model.hpp"
#include "simbody_test_models.hpp"

namespace musco {
namespace {

const double m = 3.0, l = 0.8, g = 9.81;

/// F = (2 + 3t, 0, 0) at point p (constant), torque (0, 0, 0.5 t); 6 rows over [0, 1].
ExternalLoads horizontalForce(const std::string& pointFrame, const Eigen::Vector3d& p) {
  ExternalLoads loads;
  loads.sourceFile = "loads.xml";
  loads.dataFile = "loads.mot";
  ExternalForceSpec f;
  f.name = "push";
  f.appliedToBody = "bob";
  f.pointExpressedInBody = pointFrame;
  f.forceIdentifier = "F";
  f.pointIdentifier = "P";
  f.torqueIdentifier = "T";
  f.forceColumns = {0, 1, 2};
  f.pointColumns = {3, 4, 5};
  f.torqueColumns = {6, 7, 8};
  loads.forces = {f};
  Table& d = loads.data;
  d.labels = {"Fx", "Fy", "Fz", "Px", "Py", "Pz", "Tx", "Ty", "Tz"};
  d.data.setZero(6, 9);
  for (int i = 0; i < 6; ++i) {
    const double t = 0.2 * i;
    d.time.push_back(t);
    d.data(i, 0) = 2 + 3 * t;
    d.data.block(i, 3, 1, 3) = p.transpose();
    d.data(i, 8) = 0.5 * t;
  }
  return loads;
}

TEST(AppliedLoads, HorizontalForceAtTheBobIsClosedForm) {
  const SimbodyModel model(test::pendulum(m, l, g, true));
  auto ws = model.makeWorkspace();
  const double theta = 0.6, u = 0.4, a = -1.3, t = 0.5;
  const Eigen::Vector3d tipInGround(l * std::sin(theta), -l * std::cos(theta), 0);
  const double fx = 2 + 3 * t, tz = 0.5 * t;
  const double expected =
      m * l * l * a + m * g * l * std::sin(theta) - l * std::cos(theta) * fx - tz;
  for (const auto& [frame, point] : {std::pair{std::string("bob"), Eigen::Vector3d(0, -l, 0)},
                                     std::pair{std::string("ground"), tipInGround}}) {
    const AppliedLoads loads(horizontalForce(frame, point), model.spec());
    ASSERT_EQ(loads.numForces(), 1);
    Eigen::VectorXd q(1), uu(1), aa(1);
    q << theta;
    uu << u;
    aa << a;
    const double tau = model.calcInverseDynamics(ws, t, q, uu, aa, &loads)[0];
    EXPECT_NEAR(tau, expected, 1e-10) << "point expressed in " << frame;
  }
}

TEST(AppliedLoads, ForceExpressedInTheBodyRotatesWithIt) {
  // In the bob frame, a force along the body's +x is perpendicular to the pendulum arm:
  // generalized force = +l·F (a moment about +z), for every θ.
  const SimbodyModel model(test::pendulum(m, l, g, false));
  auto ws = model.makeWorkspace();
  ExternalLoads spec = horizontalForce("bob", Eigen::Vector3d(0, -l, 0));
  spec.forces[0].forceExpressedInBody = "bob";
  spec.forces[0].torqueColumns = {-1, -1, -1};
  const AppliedLoads loads(spec, model.spec());
  Eigen::VectorXd q(1), zero = Eigen::VectorXd::Zero(1);
  for (double theta : {0.0, 1.0, -2.0}) {
    q << theta;
    const double tau = model.calcInverseDynamics(ws, 0.2, q, zero, zero, &loads)[0];
    EXPECT_NEAR(tau, m * g * l * std::sin(theta) - l * (2 + 3 * 0.2), 1e-10) << theta;
  }
}

TEST(AppliedLoads, UnknownBodyNamesTheFileAndBody) {
  const SimbodyModel model(test::pendulum(m, l, g, false));
  ExternalLoads spec = horizontalForce("ground", Eigen::Vector3d::Zero());
  spec.forces[0].appliedToBody = "calcn_r";
  try {
    AppliedLoads loads(spec, model.spec());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("loads.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("calcn_r"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace musco

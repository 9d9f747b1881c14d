// Joint types other than Custom/Pin: one body with its mass centre at the body origin,
// inertia diag(1, 2, 3), at q = 0, u = 0, so τ = [I·α; m·(a − g)] per mobility, in the joint's
// coordinate order (Ball/Free rotations first, Planar rz tx ty, Universal x then y).
#include <gtest/gtest.h>

#include "model/simbody_model.hpp"
#include "simbody_test_models.hpp"

namespace musco {
namespace {

const double kMass = 2.0;
const Eigen::Vector3d kGravity(-2.0, -9.81, 0.5);

ModelSpec oneBody(JointSpec::Type type, int numCoordinates) {
  ModelSpec spec;
  spec.file = "joint.osim";
  spec.gravity = {kGravity[0], kGravity[1], kGravity[2]};
  BodySpec body = test::pointMass("body", kMass, {0, 0, 0});
  body.inertia = {1, 2, 3, 0, 0, 0};
  spec.bodies = {test::pointMass("ground", 0, {0, 0, 0}), body};
  JointSpec j;
  j.name = "joint";
  j.type = type;
  j.parentBody = 0;
  j.childBody = 1;
  for (int c = 0; c < numCoordinates; ++c) {
    j.coordinates.push_back(c);
    spec.coordinates.push_back(test::rotational("q" + std::to_string(c), 0));
  }
  spec.joints = {j};
  return spec;
}

Eigen::VectorXd inverseDynamics(const ModelSpec& spec, const Eigen::VectorXd& udot) {
  const SimbodyModel model(spec);
  auto ws = model.makeWorkspace();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(udot.size());
  return model.calcInverseDynamics(ws, 0.0, zero, zero, udot, nullptr);
}

TEST(JointTypes, FreeBallSliderPlanarUniversalAreClosedForm) {
  const Eigen::Vector3d I(1, 2, 3), alpha(0.3, -0.7, 1.1), a(0.4, 2.0, -1.5);
  const Eigen::Vector3d f = kMass * (a - kGravity);
  Eigen::VectorXd free(6), freeExpected(6);
  free << alpha, a;
  freeExpected << I.cwiseProduct(alpha), f;
  EXPECT_LT((inverseDynamics(oneBody(JointSpec::Type::Free, 6), free) - freeExpected).norm(),
            1e-12);

  EXPECT_LT(
      (inverseDynamics(oneBody(JointSpec::Type::Ball, 3), alpha) - I.cwiseProduct(alpha)).norm(),
      1e-12);

  Eigen::VectorXd slider(1);
  slider << a[0];
  EXPECT_NEAR(inverseDynamics(oneBody(JointSpec::Type::Slider, 1), slider)[0], f[0], 1e-12);

  Eigen::VectorXd planar(3), planarExpected(3);
  planar << alpha[2], a[0], a[1];
  planarExpected << I[2] * alpha[2], f[0], f[1];
  EXPECT_LT((inverseDynamics(oneBody(JointSpec::Type::Planar, 3), planar) - planarExpected).norm(),
            1e-12);

  Eigen::VectorXd universal(2), universalExpected(2);
  universal << alpha[0], alpha[1];
  universalExpected << I[0] * alpha[0], I[1] * alpha[1];
  EXPECT_LT((inverseDynamics(oneBody(JointSpec::Type::Universal, 2), universal) - universalExpected)
                .norm(),
            1e-12);

  EXPECT_EQ(inverseDynamics(oneBody(JointSpec::Type::Weld, 0), Eigen::VectorXd()).size(), 0);
}

}  // namespace
}  // namespace musco

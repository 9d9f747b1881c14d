#pragma once
// Small models built in code for the model/ tests: a point-mass pendulum (Pin or CustomJoint)
// and a planar two-link pendulum, with their closed-form inverse dynamics.
#include <Eigen/Dense>
#include <cmath>

#include "io/model_spec.hpp"

namespace musco::test {

inline FunctionSpec linearFunction(double a, double b) {
  FunctionSpec f;
  f.type = FunctionSpec::Type::Linear;
  f.coefficients = {a, b};
  return f;
}

inline FunctionSpec constantFunction(double v) {
  FunctionSpec f;
  f.type = FunctionSpec::Type::Constant;
  f.value = v;
  return f;
}

inline BodySpec pointMass(const std::string& name, double mass, Vec3d com) {
  BodySpec b;
  b.name = name;
  b.mass = mass;
  b.massCenter = com;
  return b;
}

/// A joint of `type` from body `parent` to body `child`, moved by coordinate `coord`.
inline JointSpec oneCoordinateJoint(const std::string& name, JointSpec::Type type, int parent,
                                    int child, int coord) {
  JointSpec j;
  j.name = name;
  j.type = type;
  j.parentBody = parent;
  j.childBody = child;
  j.coordinates = {coord};
  return j;
}

/// A CustomJoint rotating about `axis` by coordinate `coord` (rotation1); rotation2/3 are
/// constant 0 about the other axes, translations constant 0 along x, y, z.
inline JointSpec customRevolute(const std::string& name, int parent, int child, int coord,
                                Vec3d axis) {
  JointSpec j = oneCoordinateJoint(name, JointSpec::Type::Custom, parent, child, coord);
  const Vec3d basis[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int i = 0; i < 6; ++i) {
    j.spatialTransform[i].axis = basis[i % 3];
    j.spatialTransform[i].function = constantFunction(0.0);
  }
  j.spatialTransform[0].axis = axis;
  j.spatialTransform[0].coordinates = {coord};
  j.spatialTransform[0].function = linearFunction(1.0, 0.0);
  return j;
}

/// A rotation about Z by coordinate `coord`: a CustomJoint (customRevolute) or a Pin.
inline JointSpec revoluteZ(const std::string& name, int parent, int child, int coord, bool custom) {
  return custom ? customRevolute(name, parent, child, coord, {0, 0, 1})
                : oneCoordinateJoint(name, JointSpec::Type::Pin, parent, child, coord);
}

inline CoordinateSpec rotational(const std::string& name, int joint) {
  CoordinateSpec c;
  c.name = name;
  c.joint = joint;
  c.motionType = CoordinateSpec::MotionType::Rotational;
  return c;
}

/// Ground → pin (about Z) → point mass m at (0, −l, 0) in the body; gravity (0, −g, 0).
inline ModelSpec pendulum(double m, double l, double g, bool custom) {
  ModelSpec spec;
  spec.name = "pendulum";
  spec.file = "pendulum.osim";
  spec.gravity = {0, -g, 0};
  spec.bodies = {pointMass("ground", 0, {0, 0, 0}), pointMass("bob", m, {0, -l, 0})};
  spec.joints = {revoluteZ("pin", 0, 1, 0, custom)};
  spec.coordinates = {rotational("theta", 0)};
  return spec;
}

struct TwoLink {
  double m1 = 2.0, m2 = 1.5, l1 = 0.7, l2 = 0.5, g = 9.81;

  ModelSpec spec(bool custom) const {
    ModelSpec s = pendulum(m1, l1, g, custom);
    s.bodies.push_back(pointMass("link2", m2, {0, -l2, 0}));
    JointSpec j = revoluteZ("elbow", 1, 2, 1, custom);
    j.parentOffset.translation = {0, -l1, 0};
    s.joints.push_back(j);
    s.coordinates.push_back(rotational("phi", 1));
    return s;
  }

  /// τ = M(q) q̈ + C(q, q̇) + G(q) of the planar double pendulum (angles from −y, relative).
  Eigen::Vector2d inverseDynamics(const Eigen::Vector2d& q, const Eigen::Vector2d& u,
                                  const Eigen::Vector2d& a) const {
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    Eigen::Matrix2d M;
    M(0, 0) = m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2);
    M(0, 1) = M(1, 0) = m2 * (l2 * l2 + l1 * l2 * c2);
    M(1, 1) = m2 * l2 * l2;
    const Eigen::Vector2d C(-m2 * l1 * l2 * s2 * (2 * u[0] * u[1] + u[1] * u[1]),
                            m2 * l1 * l2 * s2 * u[0] * u[0]);
    const Eigen::Vector2d G(
        (m1 + m2) * g * l1 * std::sin(q[0]) + m2 * g * l2 * std::sin(q[0] + q[1]),
        m2 * g * l2 * std::sin(q[0] + q[1]));
    return M * a + C + G;
  }

  /// q̈ = M⁻¹(τ − C − G): inverseDynamics solved for the accelerations (it is affine in a, so M's
  /// columns are differences of it).
  Eigen::Vector2d forwardDynamics(const Eigen::Vector2d& q, const Eigen::Vector2d& u,
                                  const Eigen::Vector2d& tau) const {
    const Eigen::Vector2d b = inverseDynamics(q, u, Eigen::Vector2d::Zero());
    Eigen::Matrix2d M;
    for (int j = 0; j < 2; ++j) M.col(j) = inverseDynamics(q, u, Eigen::Vector2d::Unit(j)) - b;
    return M.lu().solve(tau - b);
  }
};

}  // namespace musco::test

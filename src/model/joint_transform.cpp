#include "model/joint_transform.hpp"

#include <cmath>
#include <vector>

#include "common/error.hpp"
#include "io/model_summary.hpp"
#include "signal/function_eval.hpp"

namespace musco {

namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d bodyFixedXYZ(double a, double b, double c) {
  return (AngleAxisd(a, Vector3d::UnitX()) * AngleAxisd(b, Vector3d::UnitY()) *
          AngleAxisd(c, Vector3d::UnitZ()))
      .toRotationMatrix();
}

/// OpenSim's rule for the rotation (start 0) or translation (start 3) axes, see the header.
void makeAxesIndependent(const ModelSpec& spec, const JointSpec& joint,
                         std::array<Vector3d, 6>& axes, int start) {
  auto isIndependent = [&] {
    Matrix3d M;
    M << axes[start], axes[start + 1], axes[start + 2];
    return std::abs(M.determinant()) > 1e-9;
  };
  if (isIndependent()) return;
  std::vector<int> driven, free;
  for (int i = start; i < start + 3; ++i)
    (joint.spatialTransform[i].coordinates.empty() ? free : driven).push_back(i);
  if (driven.size() == 3 || driven.empty())
    throw InputError(spec.file, "CustomJoint '" + joint.name + "'",
                     std::string("the ") + (start == 0 ? "rotation" : "translation") +
                         " axes are not linearly independent");
  std::vector<Vector3d> basis;
  for (int i : driven) basis.push_back(axes[i]);
  if (basis.size() == 1) {
    const Vector3d a = basis[0];
    Vector3d b = a.cross(Vector3d::UnitX());
    if (b.norm() < 1e-3) b = a.cross(Vector3d::UnitY());
    basis.push_back(b / b.norm());
  }
  const Vector3d c = basis[0].cross(basis[1]);
  basis.push_back(c / c.norm());
  for (std::size_t k = 0; k < free.size(); ++k) axes[free[k]] = basis[driven.size() + k];
  if (!isIndependent())
    throw InputError(spec.file, "CustomJoint '" + joint.name + "'",
                     "the coordinate-driven axes are parallel");
}

int coordinateCount(JointSpec::Type type) {
  switch (type) {
    case JointSpec::Type::Weld:
      return 0;
    case JointSpec::Type::Pin:
    case JointSpec::Type::Slider:
      return 1;
    case JointSpec::Type::Universal:
      return 2;
    case JointSpec::Type::Ball:
    case JointSpec::Type::Planar:
      return 3;
    case JointSpec::Type::Free:
      return 6;
    case JointSpec::Type::Custom:
      break;
  }
  return -1;
}

}  // namespace

void checkJointCoordinates(const ModelSpec& spec, const JointSpec& joint) {
  const std::string where = "joint '" + joint.name + "'";
  const int nc = static_cast<int>(joint.coordinates.size());
  const int expected = coordinateCount(joint.type);
  if (expected >= 0 && nc != expected)
    throw InputError(spec.file, where,
                     std::string("a ") + jointTypeName(joint.type) + " has " +
                         std::to_string(expected) + " coordinates, found " + std::to_string(nc));
  if (joint.type != JointSpec::Type::Custom) return;
  if (nc > 6) throw InputError(spec.file, where, "a CustomJoint has at most 6 coordinates");
  customAxisMobilities(spec, joint);
}

std::array<int, 6> customAxisMobilities(const ModelSpec& spec, const JointSpec& joint) {
  const std::string where = "joint '" + joint.name + "'";
  std::array<int, 6> mobility{-1, -1, -1, -1, -1, -1};
  for (int i = 0; i < 6; ++i) {
    const TransformAxisSpec& axis = joint.spatialTransform[i];
    if (axis.coordinates.size() > 1)
      throw InputError(spec.file, where,
                       "TransformAxis " + std::to_string(i + 1) +
                           ": functions of more than one coordinate are not supported");
    if (axis.coordinates.empty()) continue;
    const int nc = static_cast<int>(joint.coordinates.size());
    int m = 0;
    while (m < nc && joint.coordinates[m] != axis.coordinates[0]) ++m;
    if (m == nc)
      throw InputError(spec.file, where,
                       "TransformAxis " + std::to_string(i + 1) +
                           " uses a coordinate that is not one of the joint's coordinates");
    mobility[i] = m;
  }
  return mobility;
}

std::array<Vector3d, 6> calcCustomJointAxes(const ModelSpec& spec, const JointSpec& joint) {
  std::array<Vector3d, 6> axes;
  for (int i = 0; i < 6; ++i) {
    const Vec3d& a = joint.spatialTransform[i].axis;
    axes[i] = Vector3d(a[0], a[1], a[2]);
    if (axes[i].norm() > 0) axes[i] /= axes[i].norm();
  }
  makeAxesIndependent(spec, joint, axes, 0);
  makeAxesIndependent(spec, joint, axes, 3);
  return axes;
}

Eigen::Isometry3d calcJointTransform(const ModelSpec& spec, const JointSpec& joint,
                                     const Eigen::VectorXd& q) {
  checkJointCoordinates(spec, joint);
  const auto qj = [&](int m) { return q[joint.coordinates[m]]; };
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  switch (joint.type) {
    case JointSpec::Type::Weld:
      break;
    case JointSpec::Type::Pin:
      X.linear() = AngleAxisd(qj(0), Vector3d::UnitZ()).toRotationMatrix();
      break;
    case JointSpec::Type::Slider:
      X.translation() = Vector3d(qj(0), 0, 0);
      break;
    case JointSpec::Type::Universal:
      X.linear() = bodyFixedXYZ(qj(0), qj(1), 0);
      break;
    case JointSpec::Type::Ball:
      X.linear() = bodyFixedXYZ(qj(0), qj(1), qj(2));
      break;
    case JointSpec::Type::Planar:
      X.linear() = AngleAxisd(qj(0), Vector3d::UnitZ()).toRotationMatrix();
      X.translation() = Vector3d(qj(1), qj(2), 0);
      break;
    case JointSpec::Type::Free:
      X.linear() = bodyFixedXYZ(qj(0), qj(1), qj(2));
      X.translation() = Vector3d(qj(3), qj(4), qj(5));
      break;
    case JointSpec::Type::Custom: {
      const std::array<Vector3d, 6> axes = calcCustomJointAxes(spec, joint);
      Matrix3d R = Matrix3d::Identity();
      Vector3d p = Vector3d::Zero();
      for (int i = 0; i < 6; ++i) {
        const TransformAxisSpec& axis = joint.spatialTransform[i];
        const std::string what =
            "joint '" + joint.name + "' TransformAxis " + std::to_string(i + 1);
        double f = 0.0;
        try {
          f = CompiledFunction(axis.function, what)
                  .calcValue(axis.coordinates.empty() ? 0.0 : q[axis.coordinates[0]]);
        } catch (const InputError&) {
          throw;
        } catch (const Error& e) {
          throw InputError(spec.file, what, e.what());
        }
        if (i < 3)
          R = R * AngleAxisd(f, axes[i]).toRotationMatrix();
        else
          p += f * axes[i];
      }
      X.linear() = R;
      X.translation() = p;
      break;
    }
  }
  return X;
}

Eigen::Isometry3d calcOffsetTransform(const FrameOffsetSpec& frame) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = bodyFixedXYZ(frame.orientation[0], frame.orientation[1], frame.orientation[2]);
  X.translation() = Vector3d(frame.translation[0], frame.translation[1], frame.translation[2]);
  return X;
}

FrameOffsetSpec toFrameOffset(const Eigen::Isometry3d& X) {
  const Matrix3d R = X.linear();
  FrameOffsetSpec f;
  const double a = std::atan2(-R(1, 2), R(2, 2));
  // The residual Ry(θ1)·Rz(θ2) = Rx(−θ0)·R fixes θ1 and θ2 to round-off even where θ0 is ill
  // determined (near θ1 = ±π/2 an error in θ0 moves R only by that error times cos θ1).
  const Matrix3d M = AngleAxisd(-a, Vector3d::UnitX()).toRotationMatrix() * R;
  f.orientation = {a, std::atan2(M(0, 2), M(2, 2)), std::atan2(M(1, 0), M(1, 1))};
  for (int i = 0; i < 3; ++i) f.translation[i] = X.translation()[i];
  return f;
}

}  // namespace musco

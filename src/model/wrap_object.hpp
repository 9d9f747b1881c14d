#pragma once
// A wrap object ready for evaluation: its type and dimensions, the pose X_BW of its frame W in
// its body B (W's rotation is the body-fixed X-Y-Z sequence `xyz_body_rotation`, its origin
// `translation`; opensim-algorithms.md §2.0), and the parsed quadrant. wrapLine dispatches to
// the routine of its type, with P1, P2 and the result in W: WrapCylinder (§2.1), WrapSphere
// (§2.2), WrapEllipsoid (§2.3; the only one that uses the PathWrap method) and WrapTorus (§2.4).
#include <Eigen/Geometry>
#include <string>

#include "io/model_spec.hpp"
#include "model/wrap_common.hpp"
#include "model/wrap_ellipsoid.hpp"

namespace musco {

class WrapObject {
 public:
  /// `file` names the model in messages.
  WrapObject(const WrapObjectSpec& spec, const std::string& file);

  const std::string& name() const { return name_; }
  int body() const { return body_; }
  bool active() const { return active_; }
  const Eigen::Isometry3d& poseInBody() const { return X_BW_; }

  /// `method` is the PathWrap's (parseWrapMethod(PathWrapSpec::method)); only an ellipsoid
  /// reads it.
  WrapResult wrapLine(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2, bool singleWrap,
                      WrapMethod method = WrapMethod::hybrid) const;
  /// The same for T = double or DualL (wrap_common.hpp).
  template <class T>
  WrapResultT<T> wrapLine(const Vector3T<T>& P1, const Vector3T<T>& P2, bool singleWrap,
                          WrapMethod method = WrapMethod::hybrid) const;

 private:
  std::string name_;
  WrapObjectSpec::Type type_;
  int body_ = 0;
  bool active_ = true;
  Eigen::Isometry3d X_BW_ = Eigen::Isometry3d::Identity();
  WrapQuadrant quadrant_;
  double radius_ = 1, length_ = 1;
  Eigen::Vector3d dimensions_ = Eigen::Vector3d::Ones();
  double innerRadius_ = 0, outerRadius_ = 0;
};

/// Body-fixed X-Y-Z rotation R = Rx(a)·Ry(b)·Rz(c) (OpenSim's xyz_body_rotation, orientation).
Eigen::Matrix3d bodyFixedXYZ(const Vec3d& angles);

}  // namespace musco

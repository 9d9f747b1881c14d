#pragma once
// Joint and offset-frame transforms computed from a ModelSpec without Simbody, equal to what
// SimbodyModel's mobilizers compute (simbody_model.hpp; opensim-formats.md §3.1):
//
//   offset frame   X = (R, p),  R = Rx(θ0)·Ry(θ1)·Rz(θ2) (body-fixed X-Y-Z), p = translation
//   X_FM(q), the child offset frame M in the parent offset frame F:
//     Custom     R = Rot(f1(x1), a1)·Rot(f2(x2), a2)·Rot(f3(x3), a3),
//                p = f4(x4)·a4 + f5(x5)·a5 + f6(x6)·a6,
//                x_i = q of axis i's coordinate (0 for an axis without one), a_i from
//                calcCustomJointAxes, f_i evaluated by signal/function_eval (every type)
//     Pin        R = Rz(q0)                       Slider     p = (q0, 0, 0)
//     Universal  R = Rx(q0)·Ry(q1)                Ball       R = Rx(q0)·Ry(q1)·Rz(q2)
//     Planar     R = Rz(q0), p = (q1, q2, 0)      Free       Ball's R, p = (q3, q4, q5)
//     Weld       identity
// with q0…q5 the joint's own coordinates in joint order. Angles in rad, lengths in m.
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "io/model_spec.hpp"

namespace musco {

/// Throws InputError (naming spec.file and the joint) unless the joint has as many coordinates
/// as its type needs (Custom: at most 6, each TransformAxis driven by at most one of the
/// joint's own coordinates).
void checkJointCoordinates(const ModelSpec& spec, const JointSpec& joint);

/// Custom only: per TransformAxis, the position of its coordinate in joint.coordinates, or −1.
std::array<int, 6> customAxisMobilities(const ModelSpec& spec, const JointSpec& joint);

/// The six unit axes of a CustomJoint after OpenSim's rule: if the three rotation (or
/// translation) axes are not independent (|det| ≤ 1e-9), the axes driven by coordinates are
/// kept in order and the others replaced by cross products of them. Throws InputError when no
/// independent set can be formed.
std::array<Eigen::Vector3d, 6> calcCustomJointAxes(const ModelSpec& spec, const JointSpec& joint);

/// X_FM of `joint` at q (indexed by ModelSpec coordinate; only the joint's entries are read).
Eigen::Isometry3d calcJointTransform(const ModelSpec& spec, const JointSpec& joint,
                                     const Eigen::VectorXd& q);

Eigen::Isometry3d calcOffsetTransform(const FrameOffsetSpec& frame);

/// The offset frame of X: θ0 = atan2(−R12, R22), then from M = Rx(−θ0)·R = Ry(θ1)·Rz(θ2):
/// θ1 = atan2(M02, M22), θ2 = atan2(M10, M11). calcOffsetTransform gives R back to round-off
/// for every R, gimbal lock (θ1 = ±π/2) included.
FrameOffsetSpec toFrameOffset(const Eigen::Isometry3d& X);

}  // namespace musco

#pragma once
// weldJoints: replaces the named joints by WeldJoints (Moco's ModOpReplaceJointsWithWelds) on a
// ModelSpec before it is built, keeping the model's default pose: each welded joint's parent
// offset becomes
//   X_PF' = X_PF · X_FM(q₀),
// X_FM from model/joint_transform (every joint type; CustomJoint SpatialTransforms with any
// OpenSim function), q₀ the default pose: every coordinate at its default value, then every
// enforced coupler's dependent set to s·f(q₀ of its independent) (CoordinateCouplers::
// complete, what OpenSim's assembly of the default state does). The child offset is kept. When
// X_FM(q₀) is the identity (subtalar and mtp at default 0) the offsets are kept bit for bit.
// NOTE: OpenSim 4's ModelFactory::replaceJointWithWeldJoint, as we recall its source (not
// available here to check), builds the WeldJoint from the two offset frames unchanged, i.e.
// welds at X_FM = I. Both agree exactly when X_FM(q₀) = I; otherwise musco deliberately keeps
// the default pose (a knee welded at its default angle stays where the model draws it).
//
// The welded joints' coordinates are removed and every index is renumbered. What depended on
// a removed coordinate c is frozen at q₀[c], so the welded model at any pose equals the
// original with those coordinates at q₀:
//   - ConditionalPathPoint on c: a fixed point if active at q₀[c] (r0 − 1e-5 ≤ q ≤ r1 + 1e-5),
//     otherwise a conditional point that is never active;
//   - MovingPathPoint component on c: Constant f(clamp(q₀[c], range of c));
//   - FunctionBasedPath argument on c: held at q₀[c] (its frozen value);
//   - CoordinateActuator and CoordinateLimitForce on c: removed;
//   - enforced coupler whose dependent is removed: removed (the dependent is welded; its
//     independent stays free);
//   - enforced coupler whose independent is removed: its dependent d is fixed at q₀[d] too and
//     removed with the coupler; d's joint is then welded as well when all its coordinates are
//     removed (Rajagopal's walker_knee_r takes patellofemoral_r with it). Chains of couplers
//     are followed. If d's joint keeps other coordinates, that is an InputError naming the
//     coupler and the joint (a joint cannot lose one coordinate here);
//   - disabled couplers on c: removed.
// Every removal and every joint welded on account of a coupler is listed in spec.skipped.
// Unknown joint names are InputErrors; WeldJoints are left as they are.
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco {

void weldJoints(ModelSpec& spec, const std::vector<std::string>& jointNames);

}  // namespace musco

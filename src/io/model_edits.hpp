#pragma once
// Edits on a ModelSpec before it is built (what Moco's ModelProcessor operators do to a Model).
//
// weldJoints: each named joint becomes a WeldJoint whose parent offset reproduces the joint's
// transform at the coordinates' default values, X_PF' = X_PF · X_FM(q_default) (for
// CustomJoint, X_FM from its SpatialTransform; exactly the old offsets when X_FM is the
// identity, the usual subtalar/mtp case). The joint's coordinates are removed and every
// reference is renumbered; what depended on them is frozen at the default value:
// ConditionalPathPoints become fixed (active at the default) or never active, MovingPathPoint
// components become constants, CoordinateActuators and CoordinateLimitForces on them are
// removed (listed in `skipped`), couplers whose dependent coordinate is removed are removed.
// A coupler whose independent coordinate is removed while its dependent stays, and functions
// that cannot be evaluated here (splines; evaluation lives in signal/), are InputErrors.
//
// removeMuscles: removes the named muscles. addReserveActuators: one CoordinateActuator per
// unlocked coordinate that no enforced coupler drives, named
// `reserve_jointset_<joint>_<coordinate>` (the path /jointset/<joint>/<coordinate> with '/'
// replaced by '_'), controls in [−bound, bound] (unbounded without a bound).
// appendActuators: the actuators of an OpenSim ForceSet file (io/force_set_reader).
// Unknown names are InputErrors naming the edit and the name.
#include <optional>
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco {

void weldJoints(ModelSpec& spec, const std::vector<std::string>& jointNames);
void removeMuscles(ModelSpec& spec, const std::vector<std::string>& muscleNames);
void addReserveActuators(ModelSpec& spec, double optimalForce, std::optional<double> bound);
void appendActuators(ModelSpec& spec, const std::string& forceSetXmlPath);

/// "reserve_jointset_<joint>_<coordinate>" for coordinate index `coordinate`.
std::string reserveActuatorName(const ModelSpec& spec, int coordinate);

}  // namespace musco

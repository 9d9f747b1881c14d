#pragma once
// Edits on a ModelSpec before it is built (what Moco's ModelProcessor operators do to a Model).
//
// (weldJoints, which evaluates joint transforms, is model/joint_welds.)
//
// removeMuscles: removes the named muscles. addReserveActuators: one CoordinateActuator per
// unlocked coordinate that no enforced coupler drives, named
// `reserve_jointset_<joint>_<coordinate>` (the path /jointset/<joint>/<coordinate> with '/'
// replaced by '_'), controls in [−bound, bound] (unbounded without a bound).
// appendActuators: the actuators of an OpenSim ForceSet file (io/force_set_reader); one whose
// name the model already has is skipped with a warning and the model's kept, as OpenSim's
// ForceSet::append does for its tools' force_set_files. Returns the names skipped.
// Unknown names are InputErrors naming the edit and the name.
#include <optional>
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco {

void removeMuscles(ModelSpec& spec, const std::vector<std::string>& muscleNames);
void addReserveActuators(ModelSpec& spec, double optimalForce, std::optional<double> bound);
std::vector<std::string> appendActuators(ModelSpec& spec, const std::string& forceSetXmlPath);

/// "reserve_jointset_<joint>_<coordinate>" for coordinate index `coordinate`.
std::string reserveActuatorName(const ModelSpec& spec, int coordinate);

}  // namespace musco

#pragma once
// Edits on a ModelSpec before it is built (what Moco's ModelProcessor operators do to a Model).
//
// (weldJoints, which evaluates joint transforms, is model/joint_welds.)
//
// removeMuscles: removes the named muscles. addReserveActuators: Moco's ModOpAddReserves
// (ModelFactory::createReserveActuators): one CoordinateActuator per coordinate that is not
// constrained (locked, driven by an enforced coupler, or prescribed) and, by default, has no
// CoordinateActuator yet (Moco's skipCoordinatesWithExistingActuators = true; a disabled one
// counts, as in Moco's component list), named `reserve_jointset_<joint>_<coordinate>` (the path
// /jointset/<joint>/<coordinate> with '/' replaced by '_'), controls in [−bound, bound]
// (unbounded without a bound). ReserveRule::AllCoordinates adds one to actuated coordinates too.
// appendActuators: the actuators of an OpenSim ForceSet file (io/force_set_reader); one whose
// name the model already has is skipped with a warning and the model's kept, as OpenSim's
// ForceSet::append does for its tools' force_set_files. Returns the names skipped.
// Unknown names are InputErrors naming the edit and the name.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/model_spec.hpp"

namespace musco {

void removeMuscles(ModelSpec& spec, const std::vector<std::string>& muscleNames);
enum class ReserveRule {
  SkipActuatedCoordinates,  ///< Moco's default
  AllCoordinates,           ///< also where a CoordinateActuator exists (musco's earlier rule)
};

/// Which coordinates got a reserve, and which did not with the reason.
struct ReservesAdded {
  std::vector<std::string> added;
  std::vector<std::pair<std::string, std::string>> skipped;  ///< coordinate, reason
};

ReservesAdded addReserveActuators(ModelSpec& spec, double optimalForce, std::optional<double> bound,
                                  ReserveRule rule = ReserveRule::SkipActuatedCoordinates);

/// "N reserve actuators of optimal force F added (q1, q2); none on q3: locked; …".
std::string describeReserves(const ReservesAdded& reserves, double optimalForce);
std::vector<std::string> appendActuators(ModelSpec& spec, const std::string& forceSetXmlPath);

/// "reserve_jointset_<joint>_<coordinate>" for coordinate index `coordinate`.
std::string reserveActuatorName(const ModelSpec& spec, int coordinate);

}  // namespace musco

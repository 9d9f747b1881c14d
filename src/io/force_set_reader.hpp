#pragma once
// readForceSetActuators: the actuators of an OpenSim ForceSet `.xml` (the "actuators file" of
// Static Optimization, CMC and RRA setups, e.g. gait10dof_Actuators_weak.xml), resolved
// against a model: CoordinateActuator, PointActuator, TorqueActuator, in either 3.x or 4.x
// form, with OpenSim's defaults. Other entries are returned in `skipped` (never dropped
// silently). An unknown coordinate or body is an InputError naming the file, line and actuator.
#include <string>
#include <vector>

#include "io/model_spec.hpp"

namespace musco {

std::vector<ActuatorSpec> readForceSetActuators(const std::string& path, const ModelSpec& model,
                                                std::vector<std::string>& skipped);

}  // namespace musco

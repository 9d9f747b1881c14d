#pragma once
// printModelSummary: the human-readable listing `musco info` prints for a ModelSpec: bodies
// (mass), joints (type, parent → child), coordinates (motion type with units, default, range,
// flags), muscles (type, Fmax, lopt, lTs, tendon, pennation, and the path: GeometryPath points
// and wraps, or FunctionBasedPath polynomial order and coordinates), actuators (type, optimal
// force, control range), constraints, wrap objects, and everything the reader skipped.
#include <ostream>
#include <string>

#include "io/model_spec.hpp"

namespace musco {

void printModelSummary(const ModelSpec& spec, std::ostream& out);

const char* jointTypeName(JointSpec::Type type);
const char* motionTypeName(CoordinateSpec::MotionType type);
const char* muscleTypeName(MuscleSpec::Type type);
const char* actuatorTypeName(ActuatorSpec::Type type);
const char* wrapTypeName(WrapObjectSpec::Type type);

}  // namespace musco

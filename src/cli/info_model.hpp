#pragma once
// `musco info MODEL.osim`: the model summary (bodies, joints, coordinates, muscles, actuators,
// constraints, wrap objects and what was skipped).
#include <string>

namespace musco::cli {

/// Prints the summary of the model file to stdout; returns the exit code.
int printModelInfo(const std::string& path);

}  // namespace musco::cli

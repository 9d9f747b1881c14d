#pragma once
// `musco info MODEL.osim`: the model summary (bodies, joints, coordinates, muscles). Owned by
// the model reader; a placeholder until it lands.
#include <string>

namespace musco::cli {

/// Prints the summary of the model file to stdout; returns the exit code.
int printModelInfo(const std::string& path);

}  // namespace musco::cli

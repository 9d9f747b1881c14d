#pragma once
// Checks on the raw command line that CLI11 cannot express: CLI11 converts "nan" to a NaN
// double without complaint, and a NaN option value (a time, a mesh interval, a cut-off) then
// passes every `x <= 0` check and travels into the computation. No option accepts NaN.
#include <string>
#include <vector>

namespace musco::cli {

/// Throws InputError naming the option if any option value (`--opt nan`, `--opt=nan` or an
/// element of a comma-separated list) is a NaN literal. `args` exclude the program name.
void rejectNaNValues(const std::vector<std::string>& args);

}  // namespace musco::cli

#pragma once
// The coordinates input that `musco geometry` and `musco id` share: an OpenSim model, a
// coordinates table, an optional low-pass filter of the whole table and whether columns that
// match no coordinate are ignored; the options that set it and the prescribed kinematics it
// gives. The options are added one group at a time so each command keeps its own --help order
// (id lists --external-loads and the time window in between) and its own --filter text.
#include <CLI/CLI.hpp>
#include <string>

#include "io/model_spec.hpp"
#include "io/table.hpp"
#include "model/kinematics_prescription.hpp"

namespace musco::cli {

struct CoordinatesOptions {
  std::string model, kinematics;
  double filter = -1.0;  ///< Hz; -1: no filter
  bool allowExtraColumns = false;
};

/// --model and --kinematics, both required.
void addModelAndKinematicsOptions(CLI::App* cmd, CoordinatesOptions& o);
/// --filter (default -1) with the command's help text.
void addFilterOption(CLI::App* cmd, CoordinatesOptions& o, const std::string& help);
/// --allow-extra-columns.
void addAllowExtraColumnsFlag(CLI::App* cmd, CoordinatesOptions& o);

/// --function-based-paths FILE: a FunctionBasedPathSet (.xml) replacing the paths of the
/// muscles it names (io/function_based_paths.hpp), for every command that builds a model's
/// muscles (geometry, static-optimization, inverse, verify).
void addFunctionBasedPathsOption(CLI::App* cmd, std::string& file);

/// InputError unless --filter is a cut-off > 0 Hz or -1.
void checkFilterOption(const CoordinatesOptions& o);

/// The kinematics of `coordinates` (the table read from o.kinematics) for `spec`, filtered as
/// o.filter says; warns (naming the file) about the columns it ignored, such as coupler
/// dependents.
PrescribedKinematics prescribeCoordinates(const Table& coordinates, const ModelSpec& spec,
                                          const CoordinatesOptions& o);

}  // namespace musco::cli

#include "cli/coordinates_options.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "common/log.hpp"

namespace musco::cli {

void addModelAndKinematicsOptions(CLI::App* cmd, CoordinatesOptions& o) {
  cmd->add_option("--model", o.model, "OpenSim model (.osim)")->required();
  cmd->add_option("--kinematics", o.kinematics,
                  "Coordinates table (.mot/.sto; bare names or /jointset/... paths)")
      ->required();
}

void addFilterOption(CLI::App* cmd, CoordinatesOptions& o, const std::string& help) {
  cmd->add_option("--filter", o.filter, help)->default_val(-1.0);
}

void addAllowExtraColumnsFlag(CLI::App* cmd, CoordinatesOptions& o) {
  cmd->add_flag("--allow-extra-columns", o.allowExtraColumns,
                "Ignore table columns that match no coordinate (default: an error)");
}

void addFunctionBasedPathsOption(CLI::App* cmd, std::string& file) {
  cmd->add_option("--function-based-paths", file,
                  "FunctionBasedPathSet (.xml, Moco's polynomial paths) replacing the paths of "
                  "the muscles it names, as ModOpReplacePathsWithFunctionBasedPaths");
}

void checkFilterOption(const CoordinatesOptions& o) {
  if (o.filter <= 0 && o.filter != -1.0)
    throw InputError(fmt::format(
        "--filter {}: expected a cut-off frequency > 0 Hz (or -1 for no filter)", o.filter));
}

PrescribedKinematics prescribeCoordinates(const Table& coordinates, const ModelSpec& spec,
                                          const CoordinatesOptions& o) {
  KinematicsOptions options;
  options.lowpassCutoffHz = o.filter;
  options.allowExtraColumns = o.allowExtraColumns;
  PrescribedKinematics kinematics(coordinates, spec, options);
  if (!kinematics.columns().ignored.empty()) {
    std::string list;
    for (const auto& label : kinematics.columns().ignored)
      list += (list.empty() ? "" : ", ") + label;
    warning("{}: ignored {} column(s) (coupler dependents are computed from their couplers): {}",
            o.kinematics, kinematics.columns().ignored.size(), list);
  }
  return kinematics;
}

}  // namespace musco::cli

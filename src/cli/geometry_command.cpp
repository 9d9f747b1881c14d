// `musco geometry`: muscle-tendon lengths (and optionally moment arms) of every muscle of a
// model at the frames of a coordinates table, as OpenSim's GeometryPath computes them
// (opensim-algorithms.md §1–§3). Coordinates are taken as read (unless --filter), coupler
// dependents computed from their couplers. --function-based-paths replaces muscle paths by
// Moco's polynomials (io/function_based_paths.hpp); --weld welds joints at the default pose. Moment
// arms are −∂lMT/∂q by default (exact), or OpenSim's computeMomentArm (the unit-tension generalized
// force) with
// --moment-arm-definition opensim; the two differ on wrapped paths (geometry_batch.hpp).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>

#include "cli/command_registry.hpp"
#include "cli/coordinates_options.hpp"
#include "cli/muscle_geometry_tables.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/function_based_paths.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "model/geometry_batch.hpp"
#include "model/joint_welds.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"

namespace musco::cli {
namespace {

struct GeometryOptions {
  CoordinatesOptions input;
  std::string functionBasedPaths, output, momentArms, momentArmDefinition = "derivative";
  std::vector<std::string> weld;
  bool quiet = false;
};

int runGeometry(const GeometryOptions& o) {
  setQuiet(o.quiet);
  checkFilterOption(o.input);
  const auto start = std::chrono::steady_clock::now();
  ModelSpec spec = readOsim(o.input.model);
  if (!o.functionBasedPaths.empty()) applyFunctionBasedPathSet(o.functionBasedPaths, spec);
  if (!o.weld.empty()) weldJoints(spec, o.weld);
  const Table coordinates = readTable(o.input.kinematics);
  progress("muscle geometry: {} frames of {} muscles", coordinates.time.size(),
           spec.muscles.size());
  const bool withArms = !o.momentArms.empty();
  const MuscleGeometryTables t = makeMuscleGeometryTables(
      spec, coordinates, o.input, o.momentArmDefinition, "--moment-arm-definition", withArms);
  const Table& lengths = t.lengths;
  const Eigen::Index numMuscles = lengths.numColumns();
  const int nf = static_cast<int>(coordinates.time.size()), nc = t.numCoordinates;
  writeTable(o.output, lengths);
  if (withArms) writeTable(o.momentArms, t.momentArms);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  fmt::print("muscle geometry of model '{}' ({} muscles, {} coordinates)\n", spec.name, numMuscles,
             nc);
  fmt::print("frames:    {} from {:.8g} to {:.8g} s{}\n", nf, coordinates.time.front(),
             coordinates.time.back(),
             o.input.filter > 0
                 ? fmt::format(" (coordinates low-pass filtered at {:g} Hz)", o.input.filter)
                 : "");
  fmt::print("length range (m):\n");
  for (Eigen::Index m = 0; m < numMuscles; ++m)
    fmt::print("  {:<24} {:.6f} to {:.6f}\n", spec.muscles[m].name, lengths.data.col(m).minCoeff(),
               lengths.data.col(m).maxCoeff());
  fmt::print("time:      {:.3f} s\n", seconds);
  fmt::print("output:    {}\n", o.output);
  if (withArms)
    fmt::print("output:    {} (moment arms, {})\n", o.momentArms,
               o.momentArmDefinition == "opensim" ? "OpenSim computeMomentArm" : "-dlMT/dq");
  return kSuccess;
}

void addGeometryCommand(CLI::App& app) {
  auto o = std::make_shared<GeometryOptions>();
  CLI::App* command = app.add_subcommand(
      "geometry",
      "Muscle-tendon lengths and moment arms (OpenSim GeometryPath, wrapping included) at the "
      "frames of a coordinates table");
  addModelAndKinematicsOptions(command, o->input);
  addFunctionBasedPathsOption(command, o->functionBasedPaths);
  addFilterOption(command, o->input,
                  "Low-pass cut-off (Hz) applied to the whole coordinates table, as OpenSim "
                  "(padded rows kept); -1: none");
  addAllowExtraColumnsFlag(command, o->input);
  command
      ->add_option("--weld", o->weld,
                   "Joints to replace by welds at the default pose (comma separated), e.g. "
                   "joints the kinematics have no columns for")
      ->delimiter(',');
  command->add_option("--output", o->output, "Lengths table (.sto): /forceset/<muscle>|length")
      ->required();
  command->add_option("--moment-arms", o->momentArms,
                      "Moment-arm table (.sto): /forceset/<muscle>|moment_arm_<coordinate>");
  command
      ->add_option("--moment-arm-definition", o->momentArmDefinition,
                   "derivative: r = -dlMT/dq, exact; opensim: OpenSim's computeMomentArm (the "
                   "generalized force of a unit tension); they differ on wrapped paths")
      ->default_val("derivative");
  command->add_flag("--quiet", o->quiet, "No progress messages");
  command->callback([o] { setExitCode(runGeometry(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(25, addGeometryCommand);

}  // namespace musco::cli

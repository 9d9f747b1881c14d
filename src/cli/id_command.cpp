// `musco id`: inverse dynamics as OpenSim's InverseDynamicsTool computes it (muscles and
// actuators excluded, gravity and external loads applied, constraints ignored), written as an
// STO table with one `<coord>_moment` / `<coord>_force` column per coordinate in tree order.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "cli/command_registry.hpp"
#include "cli/coordinates_options.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/external_loads.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "model/inverse_dynamics.hpp"

namespace musco::cli {
namespace {

struct IdOptions {
  CoordinatesOptions input;
  std::string externalLoads, output;
  std::optional<double> t0, t1;
  bool quiet = false;
};

int runId(const IdOptions& o) {
  setQuiet(o.quiet);
  checkFilterOption(o.input);
  const auto start = std::chrono::steady_clock::now();
  const ModelSpec spec = readOsim(o.input.model);
  const SimbodyModel model(spec);
  const PrescribedKinematics kinematics =
      prescribeCoordinates(readTable(o.input.kinematics), spec, o.input);
  std::unique_ptr<AppliedLoads> loads;
  if (!o.externalLoads.empty())
    loads = std::make_unique<AppliedLoads>(readExternalLoads(o.externalLoads), spec);

  const double t0 = o.t0.value_or(kinematics.fileStartTime());
  const double t1 = o.t1.value_or(kinematics.fileEndTime());
  const std::vector<int> frames = kinematics.selectFrames(t0, t1);
  if (loads && (kinematics.rowTimes()[frames.front()] < loads->startTime() ||
                kinematics.rowTimes()[frames.back()] > loads->endTime()))
    warning("{}: the external loads cover [{:.6g}, {:.6g}] s only; they are extrapolated",
            o.externalLoads, loads->startTime(), loads->endTime());
  progress("inverse dynamics: {} frames of {} coordinates", frames.size(), model.numCoordinates());
  Table tau = solveInverseDynamics(model, kinematics, loads.get(), frames);
  writeTable(o.output, tau);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  fmt::print("inverse dynamics of model '{}' ({} coordinates)\n", spec.name,
             model.numCoordinates());
  fmt::print("frames:    {} from {:.8g} to {:.8g} s{}\n", tau.numRows(), tau.time.front(),
             tau.time.back(),
             o.input.filter > 0
                 ? fmt::format(" (coordinates low-pass filtered at {:g} Hz)", o.input.filter)
                 : "");
  fmt::print("loads:     gravity{}; muscles and actuators excluded\n",
             loads ? fmt::format(" and {} external force(s)", loads->numForces()) : "");
  fmt::print("peak |generalized force|:\n");
  for (Eigen::Index j = 0; j < tau.numColumns(); ++j) {
    Eigen::Index row = 0;
    const double peak = tau.data.col(j).cwiseAbs().maxCoeff(&row);
    const bool moment = tau.labels[j].size() > 7 &&
                        tau.labels[j].compare(tau.labels[j].size() - 7, 7, "_moment") == 0;
    fmt::print("  {:<32} {:12.4f} {} at {:.4f} s\n", tau.labels[j], peak, moment ? "N·m" : "N  ",
               tau.time[static_cast<std::size_t>(row)]);
  }
  fmt::print("time:      {:.3f} s\n", seconds);
  fmt::print("output:    {}\n", o.output);
  return kSuccess;
}

void addIdCommand(CLI::App& app) {
  auto o = std::make_shared<IdOptions>();
  CLI::App* command = app.add_subcommand(
      "id",
      "Inverse dynamics (OpenSim InverseDynamicsTool): joint moments and forces from "
      "coordinates, gravity and external loads");
  addModelAndKinematicsOptions(command, o->input);
  command->add_option("--external-loads", o->externalLoads, "ExternalLoads file (.xml)");
  addFilterOption(command, o->input,
                  "Low-pass cut-off (Hz) applied to the whole coordinates table before the time "
                  "window, as OpenSim (padded rows kept); -1: none");
  command->add_option("--t0", o->t0, "Start time (s; default: first time of the file)");
  command->add_option("--t1", o->t1, "End time (s; default: last time of the file)");
  addAllowExtraColumnsFlag(command, o->input);
  command->add_option("--output", o->output, "Output table (.sto)")->required();
  command->add_flag("--quiet", o->quiet, "No progress messages");
  command->callback([o] { setExitCode(runId(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(20, addIdCommand);

}  // namespace musco::cli

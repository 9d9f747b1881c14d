#include "cli/inverse_cli.hpp"

#include <fmt/format.h>

#include "cli/coordinates_options.hpp"
#include "common/error.hpp"

namespace musco::cli {

void addInverseProblemOptions(CLI::App* cmd, InverseProblemOptions& o,
                              const std::string& solverGroup) {
  InverseOptions& in = o.inverse;
  std::vector<CLI::Option*> solver;
  cmd->add_option("--model", in.model, "OpenSim model (.osim)")->required();
  cmd->add_option("--kinematics", in.kinematics, "Coordinates table (.mot/.sto)")->required();
  cmd->add_option("--external-loads", in.externalLoads, "ExternalLoads file (.xml)");
  cmd->add_option("--actuators", in.actuators, "OpenSim ForceSet file (.xml) of extra actuators");
  addFunctionBasedPathsOption(cmd, in.functionBasedPaths);
  cmd->add_option("--t0", in.t0, "Start time (s; default: the first time of the kinematics)");
  cmd->add_option("--t1", in.t1, "End time (s; default: the last time of the kinematics)");
  cmd->add_option("--mesh-interval", in.meshInterval, "Mesh interval (s)")->default_val(0.02);
  cmd->add_option("--transcription", o.transcription, "hermite-simpson or trapezoidal")
      ->default_val("hermite-simpson");
  cmd->add_option("--filter", in.filterHz,
                  "Low-pass cut-off for the coordinates (Hz), applied to the whole table before "
                  "the window, as OpenSim; -1: none")
      ->default_val(-1.0);
  cmd->add_flag("--allow-extra-columns", in.allowExtraColumns,
                "Ignore coordinate-table columns that match no coordinate");
  cmd->add_option("--weld", o.weld, "Joints to replace by welds (comma separated)")->delimiter(',');
  cmd->add_option("--tendon", o.tendon,
                  "model (as the file says; compliant tendons implicit), rigid, or implicit "
                  "(all compliant)")
      ->default_val("model");
  cmd->add_flag("--ignore-passive", in.ignorePassive, "Ignore passive fiber forces");
  cmd->add_option("--active-width-scale", in.activeWidthScale,
                  "Active force-length curve width scale (>= 1)");
  cmd->add_option("--fiber-damping", in.fiberDamping, "Fiber damping of every muscle");
  cmd->add_option("--reserves", in.reserves,
                  "Add a reserve actuator of this optimal force to every unconstrained "
                  "coordinate that has no CoordinateActuator yet (Moco's ModOpAddReserves)");
  cmd->add_flag("--reserves-all-coordinates", in.reservesAllCoordinates,
                "With --reserves: also on coordinates that already have a CoordinateActuator");
  cmd->add_option("--reserve-bound", in.reserveBound, "Bound |control| of the reserves");
  cmd->add_option("--reserves-weight", in.reservesWeight, "Effort weight of the reserves")
      ->default_val(1.0);
  cmd->add_option("--minimize-activations", in.minimizeActivations,
                  "Weight of an extra ∫Σa² dt cost term")
      ->default_val(0.0);
  solver.push_back(cmd->add_option("--tolerance", in.tolerance, "Ipopt convergence tolerance")
                       ->default_val(1e-3));
  solver.push_back(cmd->add_option("--constraint-tolerance", in.constraintTolerance,
                                   "Ipopt constraint violation tolerance")
                       ->default_val(1e-3));
  solver.push_back(cmd->add_option("--max-iterations", in.maxIterations, "Ipopt iteration limit")
                       ->default_val(3000));
  solver.push_back(
      cmd->add_option("--max-time", o.maxTime,
                      "Wall-clock limit on the solve (s); when reached the last iterate is written "
                      "with success=false and the exit code is 1 [none]"));
  solver.push_back(cmd->add_option("--objective-scaling", in.objectiveScaling,
                                   "Factor on the objective inside Ipopt [automatic: bounded "
                                   "variables / objective at the initial guess, so --tolerance "
                                   "bounds the relative objective error]"));
  solver.push_back(cmd->add_option("--ipopt-option", in.ipoptOptions,
                                   "NAME=VALUE: set an Ipopt option (repeatable or comma "
                                   "separated; typed by Ipopt, after musco's own settings, which "
                                   "it overrides; for experts and benchmarks: docs/cli.md)")
                       ->delimiter(','));
  solver.push_back(
      cmd->add_option("--initial-guess", in.initialGuess,
                      "bounds (activations 0.5, tendon forces in equilibrium) or "
                      "static-optimization (per-point least-effort activations, tendon forces "
                      "in equilibrium)")
          ->default_val("bounds"));
  if (!solverGroup.empty())
    for (CLI::Option* option : solver) option->group(solverGroup);
  EmgOptions& emg = in.emg;
  cmd->add_option("--emg", emg.file,
                  "EMG envelopes (.sto/.mot, one column per channel, e.g. normalised to peak 1) "
                  "that inform the excitations (docs/emg.md)");
  cmd->add_option("--emg-map", emg.map,
                  "CHANNEL=MUSCLE[+MUSCLE...] entries, comma separated (setup file: an [emg-map] "
                  "table); default: every EMG column is a muscle's name")
      ->delimiter(',');
  cmd->add_option("--emg-mode", o.emgMode,
                  "track (cost W ∫Σ(e − s·EMG)² dt) or bound (|e − s·EMG| <= --emg-band)")
      ->default_val("track");
  cmd->add_option("--emg-weight", emg.weight,
                  "Weight W of the EMG tracking cost [track: 50; bound: no tracking cost]");
  cmd->add_option("--emg-band", emg.band, "Bound mode: half-width of the band (excitation units)")
      ->default_val(0.1);
  cmd->add_option("--emg-scale-bounds", o.emgScaleBounds,
                  "LOWER,UPPER bounds of every channel's scale factor s")
      ->delimiter(',')
      ->expected(2)
      ->default_str("0.01,1");
  cmd->add_option("--emg-filter", emg.filterHz,
                  "Zero-phase low-pass cut-off for the EMG before resampling onto the grid (Hz); "
                  "-1: none")
      ->default_val(10.0);
}

void resolveInverseProblemOptions(InverseProblemOptions& o) {
  InverseOptions& in = o.inverse;
  if (o.transcription == "hermite-simpson")
    in.scheme = Scheme::HermiteSimpson;
  else if (o.transcription == "trapezoidal")
    in.scheme = Scheme::Trapezoidal;
  else
    throw InputError("--transcription: expected hermite-simpson or trapezoidal, got '" +
                     o.transcription + "'");
  if (o.tendon == "model")
    in.tendon = TendonChoice::Model;
  else if (o.tendon == "rigid")
    in.tendon = TendonChoice::Rigid;
  else if (o.tendon == "implicit")
    in.tendon = TendonChoice::Implicit;
  else
    throw InputError("--tendon: expected model, rigid or implicit, got '" + o.tendon + "'");
  in.weld = o.weld;
  if (o.maxTime && !(*o.maxTime > 0 && *o.maxTime <= 1e9))
    throw InputError(
        fmt::format("--max-time {}: expected a number of seconds in (0, 1e9]", *o.maxTime));
  in.maxTime = o.maxTime.value_or(0.0);
  if (in.filterHz <= 0 && in.filterHz != -1.0)
    throw InputError(fmt::format("--filter {}: expected a cut-off frequency > 0 Hz", in.filterHz));
  if (o.emgMode == "track")
    in.emg.mode = EmgMode::Track;
  else if (o.emgMode == "bound")
    in.emg.mode = EmgMode::Bound;
  else
    throw InputError("--emg-mode: expected track or bound, got '" + o.emgMode + "'");
  if (o.emgScaleBounds.size() != 2) throw InputError("--emg-scale-bounds: expected LOWER,UPPER");
  in.emg.scaleLower = o.emgScaleBounds[0];
  in.emg.scaleUpper = o.emgScaleBounds[1];
  if (in.emg.filterHz <= 0 && in.emg.filterHz != -1.0)
    throw InputError(fmt::format("--emg-filter {}: expected a cut-off frequency > 0 Hz, or -1",
                                 in.emg.filterHz));
}

}  // namespace musco::cli

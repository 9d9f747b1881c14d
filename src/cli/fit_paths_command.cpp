// `musco fit-paths`: Moco's PolynomialPathFitter for a model's GeometryPaths around a motion
// (model/path_fitting.hpp): one MultivariatePolynomialFunction of the coordinates each muscle
// crosses, fitted to lengths and moment arms at Latin-hypercube samples around the frames,
// written as a FunctionBasedPathSet that `--function-based-paths` and OpenSim 4.5 read. The
// summary gives each path's coordinates, order and its errors on held-out samples and on the
// motion's own frames.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>

#include "cli/command_registry.hpp"
#include "cli/coordinates_options.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/atomic_file.hpp"
#include "io/function_based_paths.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/joint_welds.hpp"
#include "model/path_fitting.hpp"

namespace musco::cli {
namespace {

struct FitPathsOptions {
  CoordinatesOptions input;
  std::vector<std::string> weld;
  std::optional<double> t0, t1;
  int frameStride = 0;  ///< 0: every row up to 100 frames
  PathFitOptions fit;
  std::string output, momentArms = "derivative";
  bool quiet = false;
};

int runFitPaths(FitPathsOptions o) {
  setQuiet(o.quiet);
  checkFilterOption(o.input);
  if (o.frameStride < 0) throw InputError("--frame-stride: expected an integer ≥ 1");
  if (o.fit.order < 0) throw InputError("--order: expected an integer ≥ 1");
  if (o.momentArms == "derivative")
    o.fit.momentArms = MomentArmDefinition::LengthDerivative;
  else if (o.momentArms == "opensim")
    o.fit.momentArms = MomentArmDefinition::UnitTension;
  else
    throw InputError("--fit-moment-arms: expected derivative or opensim, got '" + o.momentArms +
                     "'");
  const auto start = std::chrono::steady_clock::now();
  ModelSpec spec = readOsim(o.input.model);
  if (!o.weld.empty()) weldJoints(spec, o.weld);
  const PrescribedKinematics kinematics =
      prescribeCoordinates(readTable(o.input.kinematics), spec, o.input);
  const std::vector<int> rows = kinematics.selectFrames(o.t0.value_or(kinematics.fileStartTime()),
                                                        o.t1.value_or(kinematics.fileEndTime()));
  const int n = static_cast<int>(rows.size());
  const int stride = o.frameStride > 0 ? o.frameStride : std::max(1, (n + 99) / 100);
  std::vector<double> frameTimes, motionTimes;
  for (int i = 0; i < n; ++i) {
    motionTimes.push_back(kinematics.rowTimes()[rows[i]]);
    if (i % stride == 0) frameTimes.push_back(motionTimes.back());
  }
  progress("fitting {} muscles around {} frames, {} samples each", spec.muscles.size(),
           frameTimes.size(), o.fit.samplesPerFrame);
  const PathFitResult r = fitFunctionBasedPaths(spec, kinematics, frameTimes, motionTimes, o.fit);
  for (const FittedPath& p : r.paths) spec.muscles[p.muscle].functionBasedPath = p.path;
  writeFileAtomically(o.output, formatFunctionBasedPathSet(spec));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  fmt::print("function-based paths of model '{}': {} of {} muscles fitted\n", spec.name,
             r.paths.size(), spec.muscles.size());
  fmt::print(
      "samples:   {} frames from {:.8g} to {:.8g} s (every {} row(s)), {} samples each "
      "within ±{:g}° / ±{:g} m: {} fitted, {} held out; {} frames of the motion\n",
      r.frames, frameTimes.front(), frameTimes.back(), stride, o.fit.samplesPerFrame,
      o.fit.boundsDegrees, o.fit.boundsMetres, r.trainingSamples, r.heldOutSamples,
      motionTimes.size());
  fmt::print(
      "errors (mm): held-out length RMS / max, moment-arm RMS / max ({}), OpenSim "
      "moment-arm RMS; on the motion length max, moment-arm max\n",
      o.momentArms == "derivative" ? "against -dL/dq" : "against OpenSim's computeMomentArm");
  PathFitErrors worstHeldOut, worstMotion;
  std::string worstLengthMuscle, worstLengthRmsMuscle, worstArmRmsMuscle;
  for (const FittedPath& p : r.paths) {
    std::string coords;
    for (int c : p.path.coordinates)
      coords += (coords.empty() ? "" : ",") + spec.coordinates[c].name;
    fmt::print(
        "  {:<14} order {}  {:6.3f} {:6.3f}  {:6.3f} {:6.3f}  {:6.3f}  | {:6.3f} {:6.3f}  {}\n",
        spec.muscles[p.muscle].name, p.path.length.order, 1e3 * p.heldOut.lengthRms,
        1e3 * p.heldOut.lengthMax, 1e3 * p.heldOut.momentArmRms, 1e3 * p.heldOut.momentArmMax,
        1e3 * p.heldOut.openSimMomentArmRms, 1e3 * p.motion.lengthMax, 1e3 * p.motion.momentArmMax,
        coords);
    if (p.heldOut.lengthMax > worstHeldOut.lengthMax)
      worstLengthMuscle = spec.muscles[p.muscle].name;
    if (p.heldOut.lengthRms > worstHeldOut.lengthRms)
      worstLengthRmsMuscle = spec.muscles[p.muscle].name;
    if (p.heldOut.momentArmRms > worstHeldOut.momentArmRms)
      worstArmRmsMuscle = spec.muscles[p.muscle].name;
    worstHeldOut.lengthRms = std::max(worstHeldOut.lengthRms, p.heldOut.lengthRms);
    worstHeldOut.momentArmRms = std::max(worstHeldOut.momentArmRms, p.heldOut.momentArmRms);
    worstHeldOut.lengthMax = std::max(worstHeldOut.lengthMax, p.heldOut.lengthMax);
    worstHeldOut.momentArmMax = std::max(worstHeldOut.momentArmMax, p.heldOut.momentArmMax);
    worstMotion.lengthMax = std::max(worstMotion.lengthMax, p.motion.lengthMax);
    worstMotion.momentArmMax = std::max(worstMotion.momentArmMax, p.motion.momentArmMax);
  }
  for (const std::string& m : r.crossingNothing)
    warning(
        "{}: muscle '{}' has no moment arm of {:g} m on any coordinate: not fitted, it keeps "
        "its GeometryPath",
        o.input.model, m, o.fit.momentArmThreshold);
  fmt::print("worst RMS: held-out length {:.3f} mm ({}), moment arm {:.3f} mm ({})\n",
             1e3 * worstHeldOut.lengthRms, worstLengthRmsMuscle, 1e3 * worstHeldOut.momentArmRms,
             worstArmRmsMuscle);
  fmt::print(
      "worst:     held-out length {:.3f} mm ({}), moment arm {:.3f} mm; on the motion "
      "length {:.3f} mm, moment arm {:.3f} mm\n",
      1e3 * worstHeldOut.lengthMax, worstLengthMuscle, 1e3 * worstHeldOut.momentArmMax,
      1e3 * worstMotion.lengthMax, 1e3 * worstMotion.momentArmMax);
  fmt::print("time:      {:.3f} s\n", seconds);
  fmt::print("output:    {}\n", o.output);
  return kSuccess;
}

void addFitPathsCommand(CLI::App& app) {
  auto o = std::make_shared<FitPathsOptions>();
  CLI::App* c = app.add_subcommand(
      "fit-paths",
      "Fit polynomial FunctionBasedPaths to a model's muscle paths around a motion (Moco's "
      "PolynomialPathFitter)");
  addModelAndKinematicsOptions(c, o->input);
  addFilterOption(c, o->input,
                  "Low-pass cut-off (Hz) applied to the whole coordinates table; -1: none");
  addAllowExtraColumnsFlag(c, o->input);
  c->add_option("--weld", o->weld, "Joints to replace by welds at the default pose")
      ->delimiter(',');
  c->add_option("--t0", o->t0, "Start time (s; default: the first time of the kinematics)");
  c->add_option("--t1", o->t1, "End time (s; default: the last time of the kinematics)");
  c->add_option("--frame-stride", o->frameStride,
                "Sample around every N-th row (default: every row up to 100 frames)");
  c->add_option("--order", o->fit.order,
                "Polynomial order; default: the lowest of 2-6 whose training RMS errors are "
                "within 0.1 mm (length and moment arms)");
  c->add_option("--samples-per-frame", o->fit.samplesPerFrame, "Latin-hypercube samples per frame")
      ->default_val(25);
  c->add_option("--bounds", o->fit.boundsDegrees,
                "Sampling half-width around each frame, degrees (translations: 0.01 m)")
      ->default_val(10.0);
  c->add_option("--fit-moment-arms", o->momentArms,
                "Moment arms fitted with the lengths: derivative (-dL/dq, consistent with the "
                "lengths) or opensim (OpenSim's computeMomentArm, as PolynomialPathFitter)")
      ->default_val("derivative");
  c->add_option("--seed", o->fit.seed, "Seed of the sampling generator")->default_val(1);
  c->add_option("--output", o->output, "FunctionBasedPathSet file (.xml)")->required();
  c->add_flag("--quiet", o->quiet, "No progress messages");
  c->callback([o] { setExitCode(runFitPaths(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(30, addFitPathsCommand);

}  // namespace musco::cli

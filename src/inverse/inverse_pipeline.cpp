#include "inverse/inverse_pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "common/error.hpp"
#include "common/log.hpp"
#include "inverse/muscle_redundancy_precompute.hpp"
#include "inverse/static_optimization_guess.hpp"
#include "io/external_loads.hpp"
#include "io/function_based_paths.hpp"
#include "io/model_edits.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/applied_loads.hpp"
#include "model/geometry_batch.hpp"
#include "model/joint_welds.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"
#include "muscle/muscle_conversion.hpp"
#include "nlp/ipopt_solver.hpp"
#include "nlp/solver_heap.hpp"

namespace musco {
namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

DeGrooteFregly2016Overrides overridesFrom(const InverseOptions& o) {
  DeGrooteFregly2016Overrides v;
  v.activeForceWidthScale = o.activeWidthScale;
  v.fiberDamping = o.fiberDamping;
  if (o.ignorePassive) v.ignorePassiveFiberForce = true;
  // Compliant tendons are always solved in implicit mode (problem.md §1 item 3).
  v.tendonDynamicsMode = TendonDynamicsMode::Implicit;
  if (o.tendon == TendonChoice::Rigid) v.ignoreTendonCompliance = true;
  if (o.tendon == TendonChoice::Implicit) v.ignoreTendonCompliance = false;
  return v;
}

/// Muscles whose fiber, with a rigid tendon, leaves DeGrooteFregly2016's nominal range
/// l̃M ∈ [0.2, 1.8] (muscle-model.md) somewhere on the grid: little or no active force there, and
/// with a compliant tendon such a muscle can make the problem infeasible (rajagopal80's tfl,
/// 2.9–3.2 l_opt, does in implicit mode). Empty if none.
std::string describeFiberLengthRange(const std::vector<DeGrooteFregly2016Muscle>& muscles,
                                     const MuscleRedundancyData& data) {
  constexpr double kShortest = 0.2, kLongest = 1.8;
  std::vector<std::string> outside;
  for (int m = 0; m < data.numMuscles(); ++m) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int k = 0; k < data.numGridPoints(); ++k) {
      const double l =
          muscles[m]
              .calcRigidTendonOutputs(data.muscleLengths(k, m), data.muscleSpeeds(k, m), 1.0)
              .fiberLength /
          muscles[m].getParameters().optimalFiberLength;
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    if (lo < kShortest || hi > kLongest)
      outside.push_back(fmt::format("{} {:.2f}–{:.2f}", muscles[m].getName(), lo, hi));
  }
  if (outside.empty()) return std::string();
  std::string list;
  for (size_t i = 0; i < outside.size() && i < 8; ++i) list += (i ? ", " : "") + outside[i];
  if (outside.size() > 8) list += fmt::format(" and {} more", outside.size() - 8);
  return fmt::format(
      "{} muscle(s) leave the fiber-length range {}–{} l_opt with a rigid tendon: {} (little "
      "active force there; with a compliant tendon such a muscle can make the problem "
      "infeasible: check its tendon_slack_length or use --tendon rigid)",
      outside.size(), kShortest, kLongest, list);
}

/// A tendon as long as the muscle-tendon path leaves the fiber no length (lM cos α = lMT − lT
/// ≤ 0): no force is defined there, rigid or compliant.
void checkTendonFitsPath(const std::string& file, const DeGrooteFregly2016Muscle& muscle,
                         const MuscleRedundancyData& data, int m) {
  const double slack = muscle.getParameters().tendonSlackLength;
  for (int k = 0; k < data.numGridPoints(); ++k)
    if (!(data.muscleLengths(k, m) > slack))
      throw InputError(
          file, "muscle '" + muscle.getName() + "'",
          fmt::format("tendon_slack_length {} m is not shorter than the muscle-tendon path ({} m "
                      "at {} s): expected a path longer than the tendon over the window",
                      slack, data.muscleLengths(k, m), data.times[k]));
}

/// The grid has at least one mesh interval and at most kMaxMeshIntervals (about 10^7 NLP
/// variables for a model of 100 muscles; a typo like 1e-300 would overflow the count).
constexpr double kMaxMeshIntervals = 100000;

void checkMeshInterval(double meshInterval, double t0, double t1) {
  const double window = t1 - t0;
  if (meshInterval > window)
    throw InputError(fmt::format(
        "--mesh-interval {} s is longer than the window [{}, {}] s ({:.6g} s): expected at most "
        "the "
        "window, so that the grid has a mesh interval",
        meshInterval, t0, t1, window));
  if (window / meshInterval > kMaxMeshIntervals)
    throw InputError(fmt::format(
        "--mesh-interval {} s makes {:.3g} mesh intervals over the window [{}, {}] s: expected at "
        "most {:g}",
        meshInterval, window / meshInterval, t0, t1, kMaxMeshIntervals));
}

std::string describeEmg(const EmgTracking& t,
                        const std::vector<DeGrooteFregly2016Muscle>& muscles) {
  std::string channels;
  for (const TrackedEmgChannel& c : t.reference.channels) {
    channels += (channels.empty() ? "" : ", ") + c.name + " →";
    for (size_t i = 0; i < c.muscles.size(); ++i)
      channels += (i ? "+" : " ") + muscles[c.muscles[i]].getName();
  }
  return fmt::format(
      "EMG {} ({}, {} channel(s): {}; scale factors in [{}, {}])", t.reference.file,
      t.mode == EmgMode::Track
          ? fmt::format("tracked with weight {}", t.weight)
          : fmt::format(
                "band ±{}{}", t.band,
                t.weight > 0 ? fmt::format(", tracked with weight {}", t.weight) : std::string()),
      t.reference.channels.size(), channels, t.scaleBounds.lower, t.scaleBounds.upper);
}

/// The EMG options checked, the table read, mapped and put on the grid (inverse/emg_reference).
EmgTracking loadEmgTracking(const EmgOptions& o,
                            const std::vector<DeGrooteFregly2016Muscle>& muscles,
                            const std::vector<double>& times) {
  EmgTracking t;
  t.mode = o.mode;
  t.weight = o.weight.value_or(o.mode == EmgMode::Track ? 50.0 : 0.0);
  if (!(t.weight >= 0) || !std::isfinite(t.weight) || (o.mode == EmgMode::Track && t.weight == 0))
    throw InputError(fmt::format("--emg-weight {}: expected a finite weight {}", t.weight,
                                 o.mode == EmgMode::Track ? "> 0" : ">= 0"));
  if (!(o.band > 0) || !std::isfinite(o.band))
    throw InputError(fmt::format("--emg-band {}: expected a positive excitation band", o.band));
  t.band = o.band;
  if (!(o.scaleLower >= 0) || !(o.scaleLower <= o.scaleUpper) || !std::isfinite(o.scaleUpper))
    throw InputError(fmt::format("--emg-scale-bounds {},{}: expected 0 <= lower <= upper, finite",
                                 o.scaleLower, o.scaleUpper));
  t.scaleBounds = {o.scaleLower, o.scaleUpper};
  std::vector<std::string> names;
  for (const DeGrooteFregly2016Muscle& m : muscles) names.push_back(m.getName());
  t.reference = loadEmgReference(o, names, times);
  return t;
}

}  // namespace

InverseCase::InverseCase() = default;
InverseCase::~InverseCase() = default;

std::unique_ptr<InverseCase> prepareInverse(const InverseOptions& o) {
  prepareSolverHeap();  // before the model is read: loading and precompute fault pages too
  const Clock::time_point loadStart = Clock::now();
  auto c = std::make_unique<InverseCase>();
  c->options = o;
  if (o.model.empty()) throw InputError("--model is required");
  if (o.kinematics.empty()) throw InputError("--kinematics is required");
  if (!(o.meshInterval > 0)) throw InputError("--mesh-interval must be positive");

  c->spec = readOsim(o.model);
  if (!o.functionBasedPaths.empty()) applyFunctionBasedPathSet(o.functionBasedPaths, c->spec);
  if (!o.removedMuscles.empty()) removeMuscles(c->spec, o.removedMuscles);
  // Actuators before welds: the weld then drops (with a warning) a file's reserves on the
  // coordinates it removes, instead of those reserves naming a coordinate that is gone.
  if (!o.actuators.empty()) appendActuators(c->spec, o.actuators);
  if (!o.weld.empty()) weldJoints(c->spec, o.weld);
  if (o.removeAllMuscles && !c->spec.muscles.empty()) {
    std::vector<std::string> names;
    for (const MuscleSpec& m : c->spec.muscles) names.push_back(m.name);
    removeMuscles(c->spec, names);
    c->notes.push_back(fmt::format("{} muscles removed (--remove-muscles)", names.size()));
  }
  const size_t modelActuators = c->spec.actuators.size();
  ReservesAdded reserves;
  if (o.reservesAllCoordinates && !o.reserves)
    throw InputError("--reserves-all-coordinates needs --reserves OPTIMAL_FORCE");
  if (o.reserves) {
    if (!(*o.reserves > 0)) throw InputError("--reserves must be a positive optimal force");
    reserves = addReserveActuators(c->spec, *o.reserves, o.reserveBound,
                                   o.reservesAllCoordinates ? ReserveRule::AllCoordinates
                                                            : ReserveRule::SkipActuatedCoordinates);
  }
  // Never a silent drop: what the reader or the edits left out (io/model_spec.hpp).
  warnNotModelled(c->spec);
  const Table table = readTable(o.kinematics);
  KinematicsOptions kinematicsOptions;
  kinematicsOptions.lowpassCutoffHz = o.filterHz;
  kinematicsOptions.allowExtraColumns = o.allowExtraColumns;
  c->kinematics = std::make_unique<PrescribedKinematics>(table, c->spec, kinematicsOptions);
  if (!o.externalLoads.empty()) {
    const ExternalLoads loads = readExternalLoads(o.externalLoads);
    c->loads = std::make_unique<AppliedLoads>(loads, c->spec);
  }

  c->t0 = o.t0.value_or(c->kinematics->fileStartTime());
  c->t1 = o.t1.value_or(c->kinematics->fileEndTime());
  if (!(c->t1 > c->t0))
    throw InputError(
        fmt::format("the time window [{}, {}] s is empty: --t1 must exceed --t0", c->t0, c->t1));
  c->kinematics->selectFrames(c->t0, c->t1);  // throws, naming the file, outside the data
  checkMeshInterval(o.meshInterval, c->t0, c->t1);
  if (c->loads && (c->t0 < c->loads->startTime() - 1e-9 || c->t1 > c->loads->endTime() + 1e-9))
    throw InputError(o.externalLoads, 0,
                     fmt::format("the ground reaction forces cover [{}, {}] s but the window is "
                                 "[{}, {}] s",
                                 c->loads->startTime(), c->loads->endTime(), c->t0, c->t1));

  c->model = std::make_unique<SimbodyModel>(c->spec);
  c->geometry = std::make_unique<MuscleGeometry>(c->spec);

  std::vector<DeGrooteFregly2016Muscle> muscles;
  const DeGrooteFregly2016Overrides overrides = overridesFrom(o);
  int compliant = 0;
  for (size_t m = 0; m < c->spec.muscles.size(); ++m) {
    if (!c->spec.muscles[m].appliesForce) continue;
    c->muscleIndices.push_back(static_cast<int>(m));
    try {
      muscles.emplace_back(convertToDeGrooteFregly2016(c->spec.muscles[m], overrides));
    } catch (const InputError& e) {  // the muscle model names the muscle; add the model file
      if (!e.file().empty()) throw;
      throw InputError(o.model, 0, e.what());
    }
    if (!muscles.back().isTendonRigid()) ++compliant;
  }
  c->notes.push_back(fmt::format(
      "{} muscles converted to DeGrooteFregly2016 ({} compliant tendons in implicit mode, {} "
      "rigid){}",
      muscles.size(), compliant, muscles.size() - compliant,
      o.ignorePassive ? ", passive fiber forces ignored" : ""));

  std::vector<ActuatorControl> actuators;
  for (size_t a = 0; a < c->spec.actuators.size(); ++a) {
    const ActuatorSpec& act = c->spec.actuators[a];
    if (!act.appliesForce) continue;
    c->actuatorIndices.push_back(static_cast<int>(a));
    const bool reserve = a >= modelActuators;
    actuators.push_back(
        {act.name, act.minControl, act.maxControl, reserve ? o.reservesWeight : 1.0});
  }
  if (o.reserves) c->notes.push_back(describeReserves(reserves, *o.reserves));
  c->loadSeconds = secondsSince(loadStart);

  const Clock::time_point precomputeStart = Clock::now();
  c->transcriptionOptions.scheme = o.scheme;
  c->transcriptionOptions.meshInterval = o.meshInterval;
  const std::vector<double> times = gridTimes(c->transcriptionOptions, c->t0, c->t1);
  // The EMG before the precompute, so that its errors come at once.
  std::optional<EmgTracking> emg;
  if (!o.emg.file.empty()) {
    emg = loadEmgTracking(o.emg, muscles, times);
    c->notes.push_back(describeEmg(*emg, muscles));
  } else if (!o.emg.map.empty()) {
    throw InputError("--emg-map needs --emg TABLE");
  }
  MuscleRedundancyData data =
      computeMuscleRedundancyData(*c->model, *c->kinematics, c->loads.get(), *c->geometry,
                                  c->muscleIndices, c->actuatorIndices, times);
  for (int m = 0; m < data.numMuscles(); ++m) {
    bool spans = false;
    for (int k = 0; k < data.numGridPoints() && !spans; ++k)
      spans = data.momentArms[k].col(m).cwiseAbs().maxCoeff() > 0;
    if (!spans)
      throw InputError(o.model, "muscle '" + muscles[m].getName() + "'",
                       "spans no prescribed coordinate (its moment arms are zero about every "
                       "unlocked coordinate over the window): remove it or unlock a coordinate");
    checkTendonFitsPath(o.model, muscles[m], data, m);
  }
  if (std::string note = describeFiberLengthRange(muscles, data); !note.empty())
    c->notes.push_back(std::move(note));
  MuscleRedundancyOptions problemOptions;
  problemOptions.activationWeight = o.minimizeActivations;
  problemOptions.emg = std::move(emg);
  c->problem = std::make_unique<MuscleRedundancyProblem>(std::move(muscles), std::move(actuators),
                                                         std::move(data), problemOptions);
  c->transcription = createTranscription(c->problem->getOcp(), c->transcriptionOptions);
  c->precomputeSeconds = secondsSince(precomputeStart);
  return c;
}

IpoptOptions ipoptOptionsOf(const InverseOptions& o) {
  IpoptOptions ipopt;
  ipopt.tolerance = o.tolerance;
  ipopt.constraintTolerance = o.constraintTolerance;
  ipopt.maxIterations = o.maxIterations;
  ipopt.maxWallTime = o.maxTime;
  if (o.objectiveScaling) {
    if (!(*o.objectiveScaling > 0)) throw InputError("--objective-scaling must be positive");
    ipopt.objectiveScaling = *o.objectiveScaling;
  }
  ipopt.progress = o.progress;
  appendIpoptOptions(o.ipoptOptions, ipopt.textOptions);
  return ipopt;
}

// μ0 = 0.01 instead of Ipopt's 0.1. The automatic objective scaling puts the scaled objective
// at the guess at n_b/11 (nlp/ipopt_solver.hpp), while the barrier term there is ≈ 1.4·μ·n_b
// (activations 0.5 in [0.01, 1]): at μ0 = 0.1 the barrier outweighs the effort it is to
// minimise. Measured 2026-12-21 (tools/bench/inverse_bench.py, three interleaved batches of 3
// runs, μ0 0.1 -> 0.01 through --ipopt-option; objectives against each case's 1e-8 optimum):
//   case                       iterations  wall s        objective error
//   rajagopal80 study          28 -> 23    1.49 -> 1.16  3.0e-6 -> 1.8e-6  (45 -> 32 LDLT)
//   rajagopal80 Moco fbp       18 -> 15    0.96 -> 0.82  4.2e-5 -> 2.6e-5
//   rajagopal80 Moco geometry  19 -> 20    1.05 -> 1.07  4.4e-5 -> 2.7e-5
//   gait10dof18musc cycle      16 -> 15    0.40 -> 0.40  5.8e-5 -> 5.8e-5
//   rajagopal18 preset         18 -> 19    0.19 -> 0.19  6.3e-5 -> 6.3e-5
// (wall s: the median of the three batch medians.)
// The counts move irregularly with μ0 (rajagopal80: 0.03 -> 20 iterations but error 7e-6,
// 0.02 -> 25, 0.005 -> 27, 0.001 -> 30): 0.01 was the only value tried that is nowhere less
// accurate and lowers the 80-muscle cases. It costs iterations on problems whose reserves carry
// what the muscles do not cover (tools/bench/scaling.py's 18-muscle subset of rajagopal80:
// 68 -> 100; its 320-muscle duplicate 53 -> 87): docs/scaling.md.
IpoptOptions muscleRedundancyIpoptOptionsOf(const InverseOptions& o) {
  IpoptOptions ipopt = ipoptOptionsOf(o);
  ipopt.initialBarrier = 0.01;
  return ipopt;
}

InverseSolution solveInverse(const InverseCase& c, const IterationCallback& onIteration) {
  const Clock::time_point start = Clock::now();
  Eigen::MatrixXd guess;
  if (c.options.initialGuess == "bounds")
    guess = c.problem->calcInitialGuess(0.5);
  else if (c.options.initialGuess == "static-optimization")
    guess = staticOptimizationGuess(*c.problem);
  else
    throw InputError("--initial-guess: expected 'bounds' or 'static-optimization', got '" +
                     c.options.initialGuess + "'");
  IpoptOptions ipopt = muscleRedundancyIpoptOptionsOf(c.options);
  ipopt.onIteration = onIteration;
  InverseSolution s;
  s.result = solveWithIpopt(*c.transcription, c.transcription->packTrajectory(guess), ipopt);
  s.trajectory = c.transcription->unpackTrajectory(s.result.x.data());
  s.solveSeconds = secondsSince(start);
  return s;
}

Eigen::MatrixXd calcForceBalanceResiduals(const InverseCase& c, const Eigen::MatrixXd& Z) {
  const OcpFunction& balance = c.problem->getForceBalance();
  const MuscleRedundancyData& data = c.problem->getData();
  Eigen::MatrixXd residuals(data.numGridPoints(), balance.numOutputs());
  Eigen::VectorXd row(balance.numOutputs());
  for (int k = 0; k < data.numGridPoints(); ++k) {
    const Eigen::VectorXd z = Z.row(k).transpose();
    balance.calc({k, data.times[k], false}, z.data(), row.data());
    residuals.row(k) = row.transpose();
  }
  return residuals;
}

}  // namespace musco

#include "cli/calibration_run.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>

#include "calibrate/calibration_solve.hpp"
#include "calibrate/parameter_identifiability.hpp"
#include "cli/solve_failure.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "inverse/solution_tables.hpp"
#include "io/osim_muscle_property_edit.hpp"
#include "muscle/degroote_fregly_curves.hpp"

namespace musco::cli {
namespace {

namespace fs = std::filesystem;

std::string readWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the model file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The model property value of an estimate: lopt₀λo, lTs₀λs, or the tendon strain at one
/// normalised force of kT (εT0 = ln((1 + c3)/c1)/kT + c2 − 1, the inverse of the muscle's kT).
double propertyValue(const DeGrooteFregly2016Muscle& m, MuscleParameter kind, double estimate) {
  switch (kind) {
    case MuscleParameter::OptimalFiberLength:
      return estimate * m.getParameters().optimalFiberLength;
    case MuscleParameter::TendonSlackLength:
      return estimate * m.getParameters().tendonSlackLength;
    case MuscleParameter::TendonStiffness:
      return std::log((1.0 + dgf::kTendonC3) / dgf::kTendonC1) / estimate + dgf::kTendonC2 - 1.0;
  }
  return estimate;
}

MuscleProperty propertyOf(MuscleParameter kind) {
  switch (kind) {
    case MuscleParameter::OptimalFiberLength:
      return MuscleProperty::OptimalFiberLength;
    case MuscleParameter::TendonSlackLength:
      return MuscleProperty::TendonSlackLength;
    case MuscleParameter::TendonStiffness:
      break;
  }
  return MuscleProperty::TendonStrainAtOneNormForce;
}

}  // namespace

CalibrationRun runCalibration(CalibrationManifest manifest, bool showProgress,
                              const IterationCallback& onIteration) {
  CalibrationRun run;
  const std::string& model = manifest.trials.front().inverse.model;
  run.modelPath = model;
  for (const CalibrationTrialOptions& t : manifest.trials)
    if (fs::path(t.inverse.model).lexically_normal() != fs::path(model).lexically_normal())
      throw InputError(fmt::format(
          "{}: trial '{}' uses model '{}', trial '{}' '{}': a calibration is of one model",
          manifest.file, t.name, t.inverse.model, manifest.trials.front().name, model));

  std::vector<std::unique_ptr<InverseCase>> cases;
  std::vector<CalibrationTrial> trials;
  for (CalibrationTrialOptions& t : manifest.trials) {
    t.inverse.progress = showProgress;
    if (showProgress) progress("trial '{}': {:.4g}–{:.4g} s", t.name, *t.inverse.t0, *t.inverse.t1);
    cases.push_back(prepareInverse(t.inverse));
    trials.push_back({t.name, cases.back().get(), t.fiberLengths});
  }
  if (std::none_of(cases.begin(), cases.end(),
                   [](const auto& c) { return c->problem->getEmg() != nullptr; }) &&
      std::all_of(trials.begin(), trials.end(),
                  [](const CalibrationTrial& t) { return t.fiberLengths.empty(); }))
    warning(
        "no trial has EMG (emg = \"…\") or fiber-length targets: the parameters will only "
        "lower the effort, not fit measurements; see docs/calibrate.md");
  // The problem's InputErrors (a muscle not in the model, a rigid tendon) name the manifest.
  std::unique_ptr<CalibrationProblem> built, builtFixed;
  try {
    built = std::make_unique<CalibrationProblem>(trials, manifest.spec);
    builtFixed = std::make_unique<CalibrationProblem>(trials, manifest.spec.withParametersFixed());
  } catch (const InputError& e) {
    throw InputError(manifest.file + ": [calibrate]: " + e.what());
  }
  const CalibrationProblem& problem = *built;
  if (showProgress)
    progress("phase 1: the trials with the nominal parameters; phase 2: the parameters free");
  CalibrationSolution solution = solveCalibration(problem, builtFixed.get(), onIteration);
  const SolveResult& r = solution.result;
  const Transcription& tr = *solution.transcription;
  run.success = r.success;

  const std::vector<CalibrationParameter>& parameters = problem.getParameters();
  const std::vector<ParameterIdentifiability> identifiability =
      assessIdentifiability(problem, solution.trajectory);
  const auto& muscles = problem.getTrial(0).problem->getMuscles();

  auto out = std::back_inserter(run.summary);
  const auto plural = [](size_t n) { return n == 1 ? "" : "s"; };
  fmt::format_to(out, "musco calibrate: model '{}', {} trial{}, {} parameter{} of {} muscle{}\n",
                 cases.front()->spec.name, trials.size(), plural(trials.size()), parameters.size(),
                 plural(parameters.size()), manifest.spec.muscles.size(),
                 plural(manifest.spec.muscles.size()));
  fmt::format_to(out, "transcription: {}, {} intervals per trial; {} variables, {} constraints\n",
                 toString(cases.front()->transcriptionOptions.scheme), tr.getMesh().numIntervals,
                 tr.numVariables(), tr.numConstraints());
  for (int i = 0; i < problem.numTrials(); ++i)
    fmt::format_to(out, "  trial {:<16} {:.4g}–{:.4g} s\n", problem.getTrialName(i), cases[i]->t0,
                   cases[i]->t1);
  fmt::format_to(out,
                 "ipopt: {} ({}), {} iterations with the nominal parameters, then {} with them "
                 "free; objective {:.10g}, {:.3f} s\n",
                 r.statusText, r.success ? "success" : "FAILED", solution.phaseOneIterations,
                 r.iterations, r.objective, solution.solveSeconds);
  for (const auto& [name, value] : r.objectiveTerms)
    fmt::format_to(out, "  objective_{:<28} {:.10g}\n", name, value);

  // Estimates: the table and the model edits.
  run.estimates =
      "muscle\tparameter\tnominal\testimate\tscale\tchange_percent\tidentifiable\treason\t"
      "conditional_sensitivity\tmoment_sensitivity\tforce_sensitivity\tmoment_arm\t"
      "peak_activation\n";
  std::vector<MusclePropertyEdit> edits;
  fmt::format_to(out, "{:<16} {:<22} {:>12} {:>12} {:>9}  {}\n", "muscle", "parameter", "nominal",
                 "estimate", "change", "identifiable (sensitivity, N·m: conditional / alone)");
  for (size_t p = 0; p < parameters.size(); ++p) {
    const CalibrationParameter& q = parameters[p];
    const DeGrooteFregly2016Muscle& m = muscles[q.muscleIndex];
    const double estimate = solution.estimates[p];
    const double nominalValue = propertyValue(m, q.kind, q.nominal);
    const double value = propertyValue(m, q.kind, estimate);
    const double change = 100.0 * (estimate / q.nominal - 1.0);
    const ParameterIdentifiability& id = identifiability[p];
    const char* kind = toString(q.kind);
    // The table lists kT itself; the model takes the strain it implies.
    const double listedNominal =
        q.kind == MuscleParameter::TendonStiffness ? q.nominal : nominalValue;
    const double listed = q.kind == MuscleParameter::TendonStiffness ? estimate : value;
    run.estimates += fmt::format(
        "{}\t{}\t{}\t{}\t{}\t{:.6g}\t{}\t{}\t{:.6g}\t{:.6g}\t{:.6g}\t{:.6g}\t{:.6g}\n", q.muscle,
        kind, listedNominal, listed, estimate / q.nominal, change, id.identifiable ? "yes" : "no",
        id.identifiable ? "-" : id.reason, id.conditionalSensitivity, id.momentSensitivity,
        id.forceSensitivity, id.momentArm, id.peakActivation);
    fmt::format_to(out, "{:<16} {:<22} {:>12.6g} {:>12.6g} {:>+8.2f}%  {} ({:.3g} / {:.3g})\n",
                   q.muscle, kind, listedNominal, listed, change,
                   id.identifiable ? "yes" : "no: " + id.reason, id.conditionalSensitivity,
                   id.momentSensitivity);
    edits.push_back({q.muscle, propertyOf(q.kind), value});
  }

  for (int i = 0; i < problem.numTrials(); ++i) {
    // Each trial's file carries its own objective terms under musco inverse's names (so it
    // compares key for key with that trial's inverse solution), the whole calibration's
    // objective beside them.
    InverseSolution trial;
    trial.result = r;
    trial.result.objective = 0;
    trial.result.objectiveTerms.clear();
    const std::string prefix = problem.getTrialName(i) + ":";
    for (const auto& [name, value] : r.objectiveTerms)
      if (name.rfind(prefix, 0) == 0) {
        trial.result.objectiveTerms.emplace_back(name.substr(prefix.size()), value);
        trial.result.objective += value;
      }
    trial.trajectory = problem.extractTrial(solution.trajectory, i);
    Table table = makeSolutionTable(*cases[i], trial);
    table.metadata.emplace_back("calibration_trial", problem.getTrialName(i));
    table.metadata.emplace_back("calibration_objective", fmt::format("{}", r.objective));
    run.trialNames.push_back(problem.getTrialName(i));
    run.trialSolutions.push_back(std::move(table));
  }
  if (!r.success) {
    run.failure =
        describeSolveFailure(r, {"max-iterations", "max-time"},
                             cases.front()->options.maxIterations, cases.front()->options.maxTime);
    run.failure += describeViolatedConstraints(tr, r.x, cases.front()->options.constraintTolerance);
    run.failure += describeVariablesAtBounds(tr, r.x, kMusclesAtBoundsSuggestion);
    return run;
  }
  run.calibratedModel = editMuscleProperties(readWhole(model), model, edits);
  return run;
}

}  // namespace musco::cli

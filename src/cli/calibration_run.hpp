#pragma once
// One `musco calibrate` run from a read manifest (calibration_manifest.hpp), shared by the
// command (calibrate_command.cpp) and Python's musco.calibrate, so both estimate, report and
// edit the model the same way: the trials' inverse cases, the two-phase solve
// (calibrate/calibration_solve.hpp), the identifiability of every parameter
// (calibrate/parameter_identifiability.hpp), the estimates table and the calibrated model's
// text. Writes nothing: the callers decide where the outputs go (and write none on failure).
#include <string>
#include <vector>

#include "cli/calibration_manifest.hpp"
#include "io/table.hpp"
#include "nlp/ipopt_solver.hpp"

namespace musco::cli {

struct CalibrationRun {
  bool success = false;
  /// The lines `musco calibrate` prints: model, transcription, trials, Ipopt's verdict and
  /// objective terms, one line per estimate.
  std::string summary;
  /// The estimates TSV: muscle, parameter, nominal, estimate, scale, change_percent,
  /// identifiable, reason and the sensitivities (docs/calibrate.md).
  std::string estimates;
  /// The input model's text with only the estimated properties rewritten (empty on failure).
  std::string calibratedModel;
  std::string modelPath;  ///< the input model (every trial's)
  /// Each trial's solution, musco inverse's layout, in the manifest's order: its header's
  /// objective and objective_<term> lines are the trial's own terms (named as musco inverse
  /// names them), calibration_trial its name, calibration_objective the whole problem's.
  std::vector<std::string> trialNames;
  std::vector<Table> trialSolutions;
  /// Why the solve failed (Ipopt's status, violated constraints, variables at bounds).
  std::string failure;
};

/// `manifest` as readCalibrationManifest returned it. `progress`: the progress lines on stderr
/// (the trials, the phases, Ipopt's iterations), as the command prints them; Python passes
/// false and reports iterations through `onIteration`. InputError naming the manifest for a problem
/// that cannot be built (trials of different models, a muscle not in the model, a rigid tendon).
CalibrationRun runCalibration(CalibrationManifest manifest, bool progress,
                              const IterationCallback& onIteration = {});

}  // namespace musco::cli

#pragma once
// Verification of a muscle redundancy solution by forward replay (problem.md §3): the entry
// point the CLI's `musco verify` calls, the verdict and its JSON form.
//
// verifySolution replays the muscles with CVODES (explicit tendon dynamics) and IDAS (implicit
// form), see muscle_replay.hpp, and reports
//   cvodes, idas:            ReplayErrors of the replay against the solution
//   (replay_comparison.hpp) cvodes_idas_difference:  ReplayErrors of CVODES against IDAS: both
//   integrate the same
//                            dynamics to the same tolerances, so a difference above
//                            `integratorDifference` means the replay itself cannot be trusted
//   joint_moment_rms:        per balanced coordinate, for the solution's own states and for
//                            each replay
//   statistics:              integrator counters, total and per muscle.
// Verdict `pass` = every requested integration succeeded and, for each integrator,
//   overall activation_rms ≤ activationRms,  tendon_force_rms ≤ tendonForceRms,
//   overall activation_max ≤ activationMax,  tendon_force_max ≤ tendonForceMax,
//   joint_moment_rms_e ≤ jointMomentRelative·net_rms_e + tendonForceRms·muscle_scale_e
//                        + jointMomentAbsolute  for every e,
// and the CVODES–IDAS max differences ≤ integratorDifference. Why the defaults: a and x are
// dimensionless and of order 0.1–1, so 1e-3 RMS is a 0.1 % error of a maximal contraction; the
// max thresholds (10× the RMS ones) catch a local defect (one bad grid point) that an RMS over
// the whole window dilutes; joint moments are judged relative to the moment the coordinate
// needs plus the moment error the tendon-force threshold itself allows (muscle_scale_e =
// calcMuscleMomentScale: without it a coordinate needing little net moment, e.g. a swing ankle,
// fails on tendon-force errors the tendon-force check accepts). Every failed check is a sentence in
// `failures` naming the integrator, the measured figure, the threshold and the worst muscle (or
// coordinate).
//
// The full multibody forward simulation (problem.md §3, second item) is forward_simulation.hpp:
// its own "forward" section (coordinate drift versus time) beside these, never part of the
// verdict; the muscle replay does not need Simbody.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "inverse/muscle_redundancy_problem.hpp"
#include "transcription/mesh.hpp"
#include "verify/integrator_settings.hpp"
#include "verify/muscle_replay.hpp"
#include "verify/replay_comparison.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct VerifyThresholds {
  double activationRms = 1e-3;
  double tendonForceRms = 1e-3;
  double activationMax = 1e-2;
  double tendonForceMax = 1e-2;
  double integratorDifference = 1e-5;  ///< max |CVODES − IDAS| of a and of x
  double jointMomentRelative = 1e-2;   ///< × net_rms_e
  double jointMomentAbsolute = 1e-2;   ///< N·m (rotational) or N (translational)
};

struct VerifyOptions {
  IntegratorTolerances tolerances;  ///< both integrators
  bool runCvodes = true;
  bool runIdas = true;
  VerifyThresholds thresholds;
};

struct VerifyReport {
  Scheme scheme = Scheme::HermiteSimpson;
  std::vector<double> times;  ///< the grid times the errors are measured at
  std::vector<std::string> muscleNames, coordinateNames;
  VerifyThresholds thresholds;
  bool ranCvodes = false, ranIdas = false;
  MuscleStates solution;
  MuscleReplay cvodes, idas;
  ReplayComparison cvodesErrors, idasErrors, cvodesIdasDifference;
  Eigen::VectorXd netForceRms;        ///< per coordinate (E)
  Eigen::VectorXd muscleMomentScale;  ///< per coordinate (E), calcMuscleMomentScale
  Eigen::VectorXd solutionJointMomentRms, cvodesJointMomentRms, idasJointMomentRms;
  bool pass = false;
  std::vector<std::string> failures;
};

/// `trajectory`: G × n_z at the problem's grid times (Transcription::unpackTrajectory);
/// `transcription`: the options it was solved with (its scheme decides the interpolation).
/// Throws Error when sizes or grids disagree; integration failures make `pass` false.
MUSCO_VERIFY_API VerifyReport verifySolution(const MuscleRedundancyProblem& problem,
                                             const Eigen::MatrixXd& trajectory,
                                             const TranscriptionOptions& transcription,
                                             const VerifyOptions& options = {});

/// Fills report.pass and report.failures from its figures and thresholds.
MUSCO_VERIFY_API void evaluateVerdict(VerifyReport& report);

/// The report as JSON: keys pass, failures, scheme, num_grid_points, initial_time, final_time,
/// thresholds, cvodes, idas, cvodes_idas_difference (each with overall and muscles, holding
/// activation_rms, activation_max, tendon_force_rms, tendon_force_max), joint_moment_rms and
/// statistics. NaN (a failed replay) is written as null.
MUSCO_VERIFY_API std::string toJson(const VerifyReport& report, int indent = 2);

/// A few lines for a terminal: verdict, overall figures per integrator, failures.
MUSCO_VERIFY_API std::string formatSummary(const VerifyReport& report);

}  // namespace musco

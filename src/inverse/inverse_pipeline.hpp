#pragma once
// `musco inverse` as a library call: load the model and data, apply the model edits, prescribe
// the kinematics, precompute on the grid, build and solve the muscle redundancy problem, and
// keep what the reports need. Phases are timed separately (load, precompute, solve).
#include <memory>
#include <string>
#include <vector>

#include "inverse/inverse_options.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "io/model_spec.hpp"
#include "nlp/ipopt_solver.hpp"
#include "nlp/solve_result.hpp"
#include "transcription/transcription.hpp"

namespace musco {

class SimbodyModel;
class PrescribedKinematics;
class AppliedLoads;
class MuscleGeometry;

/// A loaded and precomputed inverse problem: everything a solve, a report or a verification
/// needs. Immutable after prepareInverse().
struct InverseCase {
  InverseCase();
  ~InverseCase();
  InverseOptions options;
  ModelSpec spec;                  ///< after the edits (welds, reserves, actuators)
  std::vector<std::string> notes;  ///< what was converted or assumed, for the summary
  std::unique_ptr<SimbodyModel> model;
  std::unique_ptr<PrescribedKinematics> kinematics;
  std::unique_ptr<AppliedLoads> loads;  ///< null without --external-loads
  std::unique_ptr<MuscleGeometry> geometry;
  std::vector<int> muscleIndices;    ///< ModelSpec muscles in the problem
  std::vector<int> actuatorIndices;  ///< ModelSpec actuators in the problem
  TranscriptionOptions transcriptionOptions;
  double t0 = 0, t1 = 0;
  std::unique_ptr<MuscleRedundancyProblem> problem;
  std::unique_ptr<Transcription> transcription;
  double loadSeconds = 0, precomputeSeconds = 0;
};

/// Throws InputError for bad input (files, columns, window, a muscle that spans no balanced
/// coordinate).
std::unique_ptr<InverseCase> prepareInverse(const InverseOptions& options);

struct InverseSolution {
  SolveResult result;
  Eigen::MatrixXd trajectory;  ///< G × n_z at the grid times
  double solveSeconds = 0;
};

/// The Ipopt settings of inverse options (tolerances, limits, objective scaling, progress);
/// InputError for a non-positive objective scaling.
IpoptOptions ipoptOptionsOf(const InverseOptions& options);

/// ipoptOptionsOf() with the settings measured on the muscle redundancy problem (`musco inverse`,
/// `musco calibrate`): the barrier starts at 0.01 (inverse_pipeline.cpp, with the measurements).
IpoptOptions muscleRedundancyIpoptOptionsOf(const InverseOptions& options);

/// `onIteration` (optional) is called after every Ipopt iteration; returning false stops the
/// solve at that iterate (SolveStatus::UserStop).
InverseSolution solveInverse(const InverseCase& inverseCase,
                             const IterationCallback& onIteration = {});

/// The force-balance residual c(z) at every grid point (G × E, N·m or N).
Eigen::MatrixXd calcForceBalanceResiduals(const InverseCase& inverseCase,
                                          const Eigen::MatrixXd& trajectory);

}  // namespace musco

#pragma once
// Transcribes and solves a calibration problem (calibration_problem.hpp) with the first
// trial's transcription and Ipopt settings (the trials of a manifest share them), on the
// trials' common N intervals on τ ∈ [0, 1], in two phases:
//   1. θ held at its nominal value (the same problem with θ's bounds closed), from every trial's
//      own inverse guess: the trials' inverse solutions;
//   2. θ free, from phase 1's solution.
// Why: from the inverse's cold guess (activations 0.5) the first iterations move θ far while
// the excitations are still nowhere near the data, and Ipopt then settles in another local
// minimum. On the synthetic gait10dof18musc case started at the true θ, a one-phase solve
// ended at objective 1.0104 with θ up to 18 % off; closing θ's bounds gives 1.0034 at the
// true θ, and the two-phase solve stays within 1.6 % of it (tests/calibrate).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "calibrate/calibration_problem.hpp"
#include "nlp/ipopt_solver.hpp"
#include "nlp/solve_result.hpp"
#include "transcription/transcription.hpp"

namespace musco {

struct CalibrationSolution {
  SolveResult result;
  Eigen::MatrixXd trajectory;     ///< G × n_Z
  std::vector<double> estimates;  ///< per CalibrationProblem::getParameters() entry
  double solveSeconds = 0;
  int phaseOneIterations = 0;
  std::unique_ptr<Transcription> transcription;  ///< what was solved (for failure messages)
};

/// `fixedParameters`: `problem` with every θ bound closed at its nominal value (phase 1;
/// null: a one-phase solve). The two must have the same variables. The trials' max-time is the
/// limit of both phases together.
CalibrationSolution solveCalibration(const CalibrationProblem& problem,
                                     const CalibrationProblem* fixedParameters,
                                     const IterationCallback& onIteration = {});

}  // namespace musco

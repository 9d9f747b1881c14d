#pragma once
// Transcribes and solves a calibration problem (calibration_problem.hpp) with the first
// trial's transcription and Ipopt settings (the trials of a manifest share them): the grid is
// the trials' common N intervals on τ ∈ [0, 1], the guess every trial's own inverse guess
// with θ nominal.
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
  Eigen::MatrixXd trajectory;    ///< G × n_Z
  std::vector<double> estimates; ///< per CalibrationProblem::getParameters() entry
  double solveSeconds = 0;
  std::unique_ptr<Transcription> transcription;  ///< what was solved (for failure messages)
};

CalibrationSolution solveCalibration(const CalibrationProblem& problem,
                                     const IterationCallback& onIteration = {});

}  // namespace musco

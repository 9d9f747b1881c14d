#pragma once
// The outcome of an NLP solve: Ipopt's return status (as an enum and as Ipopt's own name, the
// text Moco writes into its solution header), counts, the objective and its breakdown, and the
// final iterate, which is kept even when the solve fails so it can be inspected or reused.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

namespace musco {

enum class SolveStatus {
  Success,            // Solve_Succeeded
  AcceptableLevel,    // Solved_To_Acceptable_Level
  MaximumIterations,  // Maximum_Iterations_Exceeded (or CPU time)
  Infeasible,         // Infeasible_Problem_Detected
  RestorationFailed,  // Restoration_Failed
  SearchDirectionTooSmall,
  Diverging,
  NumericalFailure,  // Error_In_Step_Computation, Invalid_Number_Detected
  InvalidProblem,    // Not_Enough_Degrees_Of_Freedom, Invalid_Problem_Definition, options
  UserStop,
  MaximumTime,    // IpoptOptions::maxWallTime reached (stopped by the intermediate callback)
  InternalError,  // exceptions, memory, Ipopt internal errors
};

const char* toString(SolveStatus status);

/// One line of Ipopt's iteration log, as its intermediate callback reports it.
struct IterationRecord {
  int iteration = 0;
  bool restoration = false;  ///< in the restoration phase
  double objective = 0, primalInfeasibility = 0, dualInfeasibility = 0, mu = 0;
};

struct SolveResult {
  SolveStatus status = SolveStatus::InternalError;
  std::string statusText;  // Ipopt's name, e.g. "Solve_Succeeded"
  bool success = false;    // Success or AcceptableLevel
  int iterations = 0;
  double objective = 0;
  double primalInfeasibility = 0;  // at the last iteration
  double dualInfeasibility = 0;
  double solveTime = 0;         // seconds, wall clock, Ipopt's whole run
  double objectiveScaling = 1;  // obj_scaling_factor Ipopt ran with
  Eigen::VectorXd x;            // final iterate (the guess if Ipopt never produced one)
  Eigen::VectorXd lambda;       // constraint multipliers at the final iterate
  std::vector<std::pair<std::string, double>> objectiveTerms;  // w_c ∫ L_c per cost
  std::vector<IterationRecord> history;  // every iteration, 0 (the starting point) included
};

}  // namespace musco

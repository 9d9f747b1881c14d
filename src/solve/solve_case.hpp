#pragma once
// `musco solve` as a library call: a problem file (solve/problem_file.hpp) → the model, the
// OcpProblem on it, its transcription and initial guess (prepareSolve), then Ipopt (solveCase).
// The OcpProblem (problem.md §2):
//   z = [ q_0, u_0, q_1, u_1, … (states) | x_a (controls) | υ (implicit mode), λ, γ̄ (kinematic
//         constraints: solve/solve_constraints.hpp) | body masses (solve/solve_parameters.hpp),
//         t_f (when free) ]
//   explicit: ẋ = [u; M_r⁻¹(Σ_a x_a F_a C_Iᵀe_a − C_Iᵀτ_ID)] (dynamics/multibody_explicit_dynamics)
//   implicit: ẋ = [u; υ], M_r υ + C_Iᵀτ_ID + Gᵀλ − Q = 0 (dynamics/multibody_implicit_residual)
//   min Σ_goals w_g J_g and the goals' endpoint constraints (solve/solve_goals.hpp: the goal
//   catalogue), the linear path constraints (solve/solve_path_constraints.hpp).
// Default bounds (Moco's): coordinate values within the coordinate's range, speeds [−50, 50],
// controls [min_control, max_control] of the actuator; [bounds] entries replace them.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/musculoskeletal_problem.hpp"
#include "nlp/ipopt_solver.hpp"
#include "nlp/solve_result.hpp"
#include "ocp/ocp_problem.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_model.hpp"
#include "transcription/transcription.hpp"

namespace musco {

struct SolveCase {
  ProblemFile problem;
  std::unique_ptr<SolveModel> model;
  std::unique_ptr<MusculoskeletalProblem> dynamics;  ///< the model's variables and dynamics
  std::unique_ptr<OcpProblem> ocp;
  std::unique_ptr<Transcription> transcription;
  Eigen::MatrixXd guess;               ///< G × n_z at the transcription's grid times
  std::vector<std::string> costNames;  ///< the goal of each cost term, in cost order
  std::vector<std::string> notes;
};

/// Throws InputError (naming the problem file and key, or the model or table and element).
std::unique_ptr<SolveCase> prepareSolve(const ProblemFile& problem);

struct SolveSolution {
  SolveResult result;
  Eigen::MatrixXd trajectory;  ///< G × n_z
  std::vector<double> times;   ///< grid times, stretched to the solved t_f when free
  double seconds = 0;          ///< wall time of the solve
};

/// `onIteration` (optional) is called after every Ipopt iteration; false stops the solve there.
SolveSolution solveCase(const SolveCase& prepared, bool progress,
                        const IterationCallback& onIteration = {});

}  // namespace musco

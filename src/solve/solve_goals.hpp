#pragma once
// The [goals.<name>] tables of a problem file as the OcpProblem's costs and endpoint
// constraints (docs/solve.md, "Goals"):
//   control-effort         ∫ Σ_a w_a x_a² dt                  ocp/sum_of_squares.hpp
//   final-time             t_f − t_0 (cost), or ∈ [lo, hi]     ocp/goals/final_time_goal.hpp
//   state-tracking         ∫ Σ_j w_j (z_j − r_j(t))² dt        ocp/goals/state_tracking_goal.hpp
//   periodicity            x_f ∓ x_0 = 0, or Σ (x_f ∓ x_0)²    ocp/goals/periodicity_goal.hpp
//   average-speed          (q_f − q_0)/(t_f − t_0) = v, or (… − v)²
//   ocp/goals/average_speed_goal.hpp sum-squared-states     ∫ Σ_j w_j x_j² dt
//   ocp/goals/squared_variables_goals.hpp implicit-accelerations ∫ Σ υ² dt (implicit mode) same
//   multiplier-penalty     ∫ Σ λ² dt (kinematic constraints)  same
// Cost forms of endpoint goals are endpoint costs (OcpProblem::addEndpointCost, squared by
// ocp/squared_residual.hpp). Bad references (a path that is no variable, a goal the problem
// cannot have) are InputErrors naming the problem file, the line and the key.
#include <string>
#include <vector>

#include "ocp/ocp_problem.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_model.hpp"

namespace musco {

/// Adds every goal of `p` to `ocp` (its variables, dynamics and grid already set); returns the
/// goal name of each cost term, in cost order.
std::vector<std::string> addGoals(const ProblemFile& p, const SolveModel& m,
                                  const std::vector<double>& times, OcpProblem& ocp);

}  // namespace musco

#pragma once
// The solution table of `musco solve`, as Moco writes a MocoTrajectory (problem.md §4):
//   time at every grid point (Hermite–Simpson midpoints included; stretched to the solved t_f
//   when the final time is free), states /jointset/<joint>/<coord>/value and /speed, controls
//   /forceset/<actuator>, implicit accelerations /jointset/<joint>/<coord>/accel, parameters
//   (/bodyset/<body>/mass) as constant columns;
//   header num_states num_controls num_multipliers num_derivatives num_parameters success status
//   objective num_iterations solver_duration objective_<goal> … final_time.
// The final time is no parameter column (Moco's isn't either): it is the last time and the
// header's final_time.
#include "io/table.hpp"
#include "solve/solve_case.hpp"

namespace musco {

Table makeSolveSolutionTable(const SolveCase& solveCase, const SolveSolution& solution);
/// The same table of any problem whose variables carry Moco's names (`musco track`'s too);
/// `costNames`: the goal of each cost term; `name`: the table's name.
Table makeSolutionTable(const OcpProblem& ocp, const std::vector<std::string>& costNames,
                        const SolveSolution& solution, const std::string& name);

}  // namespace musco

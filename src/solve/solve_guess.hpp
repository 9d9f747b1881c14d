#pragma once
// Initial guesses of `musco solve`, as G × n_z trajectories at the grid times (rows) in the
// problem's variable order (columns):
//  - from the bounds: per variable the midpoint of its bounds (the finite one when only one is
//    finite, 0 when neither is), except that a variable whose initial and final values are both
//    fixed gets the straight line between them: z_j(t) = z_j,0 + (t − t_0)/(t_f − t_0)·(z_j,f −
//    z_j,0). The final time, when free, is its guess.
//  - from a table (a previous solution): each variable's column, by its name, interpolated
//    linearly at the grid times after the table's time is stretched onto the window
//    (t_table = T_0 + (t − t_0)/(t_f − t_0)·(T_end − T_0)), so a solution of another final time
//    is a guess for this one. A missing column is an InputError naming the table and the column.
//    A parameter (a body mass) takes its column's first value when the table has one (musco's
//    solutions write parameters as constant columns), else its VariableInfo::guess.
#include <Eigen/Core>
#include <vector>

#include "io/table.hpp"
#include "ocp/ocp_problem.hpp"

namespace musco {

Eigen::MatrixXd calcBoundsGuess(const OcpProblem& problem, const std::vector<double>& times);

/// Parameters (the free final time) keep their VariableInfo::guess.
Eigen::MatrixXd calcTableGuess(const OcpProblem& problem, const std::vector<double>& times,
                               const Table& table);

}  // namespace musco

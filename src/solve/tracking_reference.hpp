#pragma once
// The reference of a state-tracking goal: its table (.sto/.mot) read, rotational coordinates
// converted from degrees when the header says inDegrees=yes, each column matched to a state
// (the state's path /jointset/<joint>/<coord>/value|speed, or a coordinate's bare name or any
// path ending in <coord>/value for its value), splined by a GCV spline of degree
// min(5, rows − 1) (Moco's MocoStateTrackingGoal) and evaluated at the grid times.
// InputErrors: a column that is no state, a weight naming no column, a window outside the table.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ocp/ocp_problem.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_model.hpp"

namespace musco {

struct TrackingReference {
  std::vector<int> columns;     ///< state columns of z, one per reference column
  std::vector<double> weights;  ///< per column (goal.weights, default 1)
  Eigen::MatrixXd values;       ///< G × columns, at the grid times
};

TrackingReference calcTrackingReference(const GoalEntry& goal, const ProblemFile& problem,
                                        const SolveModel& model, const std::vector<double>& times);

}  // namespace musco

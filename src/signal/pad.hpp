#pragma once
// Signal::Pad(P) of OpenSim (Common/Signal.cpp; ../shared/docs/opensim-algorithms.md §0.3):
// extend a length-N sequence x by point reflection about each end sample,
//   prefix  p_i = 2·x_0     − x_{P−i},      i = 0 … P−1,
//   suffix  s_k = 2·x_{N−1} − x_{N−2−k},    k = 0 … P−1,
// giving length N + 2P. Applied to the time column too, a uniform grid stays uniform and gains
// P times before t_0 and P after t_{N−1}. Requires 0 ≤ P ≤ N − 1.
#include <Eigen/Core>
#include <vector>

namespace musco {

/// Throws InputError if P < 0 or P > N − 1.
std::vector<double> padReflect(const std::vector<double>& x, int P);

/// padReflect applied to every column of `data` (rows = samples): (N + 2P) × columns.
Eigen::MatrixXd padReflectRows(const Eigen::MatrixXd& data, int P);

}  // namespace musco

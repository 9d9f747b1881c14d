#pragma once
// Uniform resampling as OpenSim's Storage::resample(T, 5) does it before filtering a
// non-uniform table (../shared/docs/opensim-algorithms.md §0.4 step 1):
//   new grid τ_0 = t_0, τ_{j+1} = τ_j + T (repeated addition, not t_0 + jT) while τ_j ≤ t_{N−1};
//   every column is the interpolating GCV spline of `degree` (spline.hpp) through all rows,
//   evaluated at τ_j.
// T = min_i (t_{i+1} − t_i); the table needs resampling when (t_{N−1} − t_0)/(N−1) − T > 2.2e-16.
#include <Eigen/Core>
#include <vector>

namespace musco {

/// Smallest step of `time`. Throws InputError if fewer than 2 samples.
double minTimeStep(const std::vector<double>& time);

/// OpenSim's rule: average step exceeds the minimum step by more than machine epsilon.
bool needsResampling(const std::vector<double>& time);

/// τ_0 = first, τ_{j+1} = τ_j + step while τ_j ≤ last. Throws InputError if step ≤ 0.
std::vector<double> uniformGrid(double first, double last, double step);

struct ResampledSignal {
  std::vector<double> time;
  Eigen::MatrixXd data;  ///< rows = time.size()
};

/// Resample every column of `data` (rows = samples of `time`) onto uniformGrid(t_0, t_{N−1},
/// step) with interpolating GCV splines of `degree` (OpenSim uses 5). Throws InputError on
/// size mismatch, non-increasing times or too few rows for the degree.
ResampledSignal resampleUniform(const std::vector<double>& time, const Eigen::MatrixXd& data,
                                double step, int degree = 5);

}  // namespace musco

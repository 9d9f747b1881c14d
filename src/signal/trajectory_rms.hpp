#pragma once
// The RMS difference of two trajectories as Moco's MocoTrajectory::compareContinuousVariablesRMS
// computes it (the criterion of Moco's regression tests, e.g. testMocoInverse: < 1e-2):
//   RMS = sqrt( ∫_{t_a}^{t_b} Σ_c (y_c(t) − ŷ_c(t))² dt / ((t_b − t_a)·C) )
// over the C columns of y and ŷ (the same columns in the same order), t_a = min of the two start
// times, t_b = max of the two end times. Each trajectory is splined per column (GCV spline of
// degree min(n − 1, 5), interpolating, as GCVSplineSet), a spline counts as 0 outside its own
// time range, and the integral is the trapezoidal rule on max(n, n̂) equally spaced times.
// One departure from Moco: a time within kTimeRangeSlack·(t_b − t_a) of a trajectory's range
// counts as inside it (evaluated at the range's end), so that tables whose first or last times
// differ only by printing precision (OpenSim writes 8 decimals: up to 5e-9 s) are not charged a
// whole sample of difference at that end.
// Units: those of the columns (activations and normalised tendon forces: dimensionless).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace musco {

struct SampledTrajectory {
  std::vector<double> time;  ///< strictly increasing, at least 2
  Eigen::MatrixXd values;    ///< time.size() × C
  std::string what;          ///< names it in messages (e.g. the file)
};

constexpr double kTimeRangeSlack = 1e-6;

/// Throws InputError naming `what` when sizes disagree or there are fewer than 2 samples.
double calcMocoTrajectoryRms(const SampledTrajectory& a, const SampledTrajectory& b);

}  // namespace musco

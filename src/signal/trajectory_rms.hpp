#pragma once
// The RMS difference of two trajectories as Moco's MocoTrajectory::compareContinuousVariablesRMS
// computes it (the criterion of Moco's regression tests, e.g. testMocoInverse: < 1e-2):
//   RMS = sqrt( ∫_{t_a}^{t_b} Σ_c (y_c(t) − ŷ_c(t))² dt / ((t_b − t_a)·C) )
// over the C columns `labels`, t_a = min of the two start times, t_b = max of the two end times.
// Each trajectory is splined per column (GCV spline of degree min(n − 1, 5), interpolating, as
// GCVSplineSet), a spline counts as 0 outside its own time range, and the integral is the
// trapezoidal rule on max(n, n̂) equally spaced times over [t_a, t_b].
// Units: those of the columns (activations and normalised tendon forces: dimensionless).
#include <string>
#include <vector>

#include "io/table.hpp"

namespace musco {

/// Throws InputError naming the table's file when a label is missing from either table, or a
/// table has fewer than 2 rows.
double calcMocoTrajectoryRms(const Table& a, const Table& b,
                             const std::vector<std::string>& labels);

}  // namespace musco

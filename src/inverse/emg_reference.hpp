#pragma once
// Measured EMG on the problem's grid (docs/emg.md). The table holds envelopes (rectified,
// low-passed and normalised EMG: Moco's electromyography.sto peaks at 1 per column); each
// channel drives one or more muscles through the map, all sharing the channel's scale factor s
// (a parameter of the NLP, inverse/muscle_redundancy_problem.hpp). Steps:
//   1. map channels to muscles: "CHANNEL=MUSCLE[+MUSCLE…]" entries, or, without a map, every
//      column of the table is a muscle's name;
//   2. the window [t0, t1] must lie inside the table's times (no extrapolation);
//   3. every mapped column is low-passed with the kinematics' zero-phase Butterworth
//      (signal/lowpass_filter.hpp, padded at both ends) at filterHz, unless filterHz ≤ 0: the
//      envelope's ripple would otherwise alias onto a grid of 50–100 Hz;
//   4. resampled onto the grid times (mesh points and midpoints) by linear interpolation
//      between the (filtered) samples: EMG tables are sampled at 1–2 kHz, far finer than the
//      grid, so linear interpolation adds no visible error.
// Bad input (unknown column or muscle, a muscle in two channels, a malformed entry, the window
// outside the data, non-finite samples) throws InputError naming the file or the option.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "inverse/inverse_options.hpp"

namespace musco {

struct TrackedEmgChannel {
  std::string name;            ///< the table's column
  std::vector<int> muscles;    ///< indices into the problem's muscles
  std::vector<double> values;  ///< the (filtered) envelope at each grid time
};

struct EmgReference {
  std::vector<TrackedEmgChannel> channels;  ///< in the table's column order
  std::string file;
};

/// `muscleNames`: the problem's muscles; `gridTimes`: the transcription's grid (its first and
/// last entries are the window).
EmgReference loadEmgReference(const EmgOptions& options,
                              const std::vector<std::string>& muscleNames,
                              const std::vector<double>& gridTimes);

/// Pearson's correlation between a channel's muscles' excitations and its envelope, pooled
/// over the muscles and the grid points: r of the pairs (e_m(t_k), EMG(t_k)) for every muscle
/// m of the channel and every k. The scale factor does not change r. `excitations`: G × M
/// (one column per problem muscle). NaN when either side is constant.
double emgCorrelation(const TrackedEmgChannel& channel, const Eigen::MatrixXd& excitations);

}  // namespace musco

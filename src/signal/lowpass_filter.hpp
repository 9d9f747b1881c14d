#pragma once
// The low-pass filter of OpenSim 4.4–4.5 kinematics, as InverseDynamicsTool
// (lowpass_cutoff_frequency_for_coordinates) and MocoInverse's TabOpLowPassFilter apply it
// (../shared/docs/opensim-algorithms.md §0.3, §0.4, §4 step 3, §6 step 2):
//   1. pad P = floor(N/2) rows at each end by point reflection, time included (pad.hpp);
//   2. if the padded grid is non-uniform (needsResampling), resample it at its minimum step T
//      with quintic interpolating GCV splines (resample.hpp): a new time grid;
//   3. filter every column with the zero-phase 3rd-order Butterworth at step T (butterworth.hpp);
//   4. keep the padded rows: the result has the padded (or resampled) time grid.
// Files whose times are written with few digits (gait10dof18musc: 8 decimals at 60 Hz) are
// non-uniform at 1e-8 and get resampled; padding 2·t_0 − t_k alone moves steps by ~2e-16, right
// at the threshold, so the arithmetic here follows OpenSim's operation for operation.
// Divergence: OpenSim's TableUtilities::filterLowpass keeps the pre-resampling row count after
// resampling (a latent bug that fails or truncates); here every resampled row is filtered.
#include <Eigen/Core>
#include <vector>

#include "signal/butterworth.hpp"
#include "signal/pad.hpp"
#include "signal/resample.hpp"

namespace musco {

struct FilteredSignal {
  std::vector<double> time;  ///< padded (and possibly resampled) times, s
  Eigen::MatrixXd data;      ///< rows = time.size(), same columns as the input
  int padRows = 0;           ///< P rows added at each end before resampling
  bool resampled = false;
  double step = 0.0;  ///< T used by the filter, s
};

/// Throws InputError if fewer than 4 rows, time/data sizes differ, times not strictly
/// increasing or cutoffHz ≤ 0.
FilteredSignal lowpassOpenSim(const std::vector<double>& time, const Eigen::MatrixXd& data,
                              double cutoffHz);

}  // namespace musco

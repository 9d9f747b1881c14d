#pragma once
// What an EMG-informed solve did per channel (docs/emg.md): its scale factor s and the
// correlation r between its muscles' excitations and its envelope (emg_reference.hpp,
// emgCorrelation: pooled over the channel's muscles and the grid points), for the summary of
// `musco inverse` and for tests; optionally the same r of another solution of the same grid
// and muscles (the least-effort solution, which knows no EMG), to show what the EMG changed.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "inverse/inverse_pipeline.hpp"

namespace musco {

struct EmgChannelSummary {
  std::string channel;
  std::vector<std::string> muscles;
  double scale = 0;
  double correlation = 0;          ///< of the EMG-informed solution
  double baselineCorrelation = 0;  ///< of the baseline trajectory (NaN without one)
};

/// The excitations of a trajectory of `c` (G × M, one column per problem muscle).
Eigen::MatrixXd excitationsOf(const InverseCase& c, const Eigen::MatrixXd& trajectory);

/// One entry per channel of c's EMG (empty without EMG). `baseline` (optional): a trajectory
/// of a case with the same muscles and grid (checked: throws musco::Error otherwise).
std::vector<EmgChannelSummary> summarizeEmg(const InverseCase& c, const Eigen::MatrixXd& trajectory,
                                            const InverseCase* baselineCase = nullptr,
                                            const Eigen::MatrixXd* baseline = nullptr);

/// `o` without its EMG: the least-effort problem the EMG-informed one is compared with.
InverseOptions withoutEmg(InverseOptions o);

}  // namespace musco

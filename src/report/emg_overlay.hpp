#pragma once
// EMG over the activations of `musco report --emg EMG.sto [--emg-map CHANNEL=MUSCLE,…]`.
// A channel (a column of the EMG table) goes with the muscle `--emg-map` gives it, or else with
// the muscle of exactly its name. Within the solution's time window [t0, t1] each channel e_c(t)
// is scaled to the peak of its muscle's activation,
//   ẽ_c(t) = e_c(t) · max_[t0,t1] a_m / max_[t0,t1] e_c,
// so the figure compares timing and shape (EMG carries no absolute activation). It is drawn as
// markers (circles, distinguishable from the activation's and excitation's lines in greyscale)
// on about 60 of its samples in the window, evenly picked, and its peak sample.
#include <string>
#include <vector>

#include "io/table.hpp"
#include "report/solution_figures.hpp"

namespace musco {

struct EmgChannel {
  std::string channel, muscle;
};

/// The channel–muscle pairs: `mapText` ("soleus=soleus_r,gastrocnemius=gasmed_r", may be empty)
/// first, then every other channel named as a muscle. Throws InputError naming the EMG file and
/// channel, or the map entry, for a channel not in the table, a muscle not in `muscles`, a
/// malformed entry, or when no channel goes with any muscle.
std::vector<EmgChannel> matchEmgChannels(const Table& emg, const std::vector<std::string>& muscles,
                                         const std::string& mapText);

/// Adds the scaled EMG to each matched muscle's activation figure. Throws InputError naming the
/// file and channel when a channel has no positive value within the figure's time window.
void addEmgOverlays(std::vector<ReportFigure>& figures, const Table& emg,
                    const std::vector<EmgChannel>& channels);

/// The muscles of the activation figures, in their order.
std::vector<std::string> activationFigureMuscles(const std::vector<ReportFigure>& figures);

}  // namespace musco

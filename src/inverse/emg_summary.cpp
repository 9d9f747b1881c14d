#include "inverse/emg_summary.hpp"

#include <cmath>

#include "common/error.hpp"

namespace musco {

Eigen::MatrixXd excitationsOf(const InverseCase& c, const Eigen::MatrixXd& trajectory) {
  const MuscleLayout& layout = c.problem->getLayout();
  Eigen::MatrixXd e(trajectory.rows(), static_cast<Eigen::Index>(layout.muscles.size()));
  for (size_t m = 0; m < layout.muscles.size(); ++m)
    e.col(static_cast<Eigen::Index>(m)) = trajectory.col(layout.muscles[m].excitation);
  return e;
}

std::vector<EmgChannelSummary> summarizeEmg(const InverseCase& c, const Eigen::MatrixXd& trajectory,
                                            const InverseCase* baselineCase,
                                            const Eigen::MatrixXd* baseline) {
  std::vector<EmgChannelSummary> out;
  const EmgTracking* emg = c.problem->getEmg();
  if (!emg) return out;
  const Eigen::MatrixXd e = excitationsOf(c, trajectory);
  Eigen::MatrixXd eBaseline;
  if (baselineCase && baseline) {
    const auto& a = c.problem->getMuscles();
    const auto& b = baselineCase->problem->getMuscles();
    bool same = a.size() == b.size() && baseline->rows() == trajectory.rows();
    for (size_t m = 0; same && m < a.size(); ++m) same = a[m].getName() == b[m].getName();
    if (!same) throw Error("EMG summary: the baseline has other muscles or another grid");
    eBaseline = excitationsOf(*baselineCase, *baseline);
  }
  for (size_t ch = 0; ch < emg->reference.channels.size(); ++ch) {
    const TrackedEmgChannel& channel = emg->reference.channels[ch];
    EmgChannelSummary s;
    s.channel = channel.name;
    for (int m : channel.muscles) s.muscles.push_back(c.problem->getMuscles()[m].getName());
    s.scale = c.problem->getEmgScale(trajectory, static_cast<int>(ch));
    s.correlation = emgCorrelation(channel, e);
    s.baselineCorrelation = eBaseline.size() ? emgCorrelation(channel, eBaseline) : std::nan("");
    out.push_back(std::move(s));
  }
  return out;
}

InverseOptions withoutEmg(InverseOptions o) {
  o.emg = EmgOptions{};
  return o;
}

}  // namespace musco

#include "report/emg_overlay.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {

std::vector<EmgChannel> matchEmgChannels(const Table& emg, const std::vector<std::string>& muscles,
                                         const std::string& mapText) {
  const auto isMuscle = [&](const std::string& m) {
    return std::find(muscles.begin(), muscles.end(), m) != muscles.end();
  };
  std::vector<EmgChannel> channels;
  size_t start = 0;
  while (start < mapText.size()) {
    const size_t comma = std::min(mapText.find(',', start), mapText.size());
    const std::string entry = mapText.substr(start, comma - start);
    start = comma + 1;
    const size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == entry.size())
      throw InputError("--emg-map '" + entry + "': expected CHANNEL=MUSCLE");
    EmgChannel c{entry.substr(0, eq), entry.substr(eq + 1)};
    if (!emg.findColumn(c.channel))
      throw InputError(emg.sourceFile, "channel '" + c.channel + "'",
                       "not in the EMG table (--emg-map '" + entry + "')");
    if (!isMuscle(c.muscle))
      throw InputError("--emg-map '" + entry + "': the solution has no muscle '" + c.muscle + "'");
    channels.push_back(c);
  }
  for (const std::string& label : emg.labels) {
    const bool mapped = std::any_of(channels.begin(), channels.end(),
                                    [&](const EmgChannel& c) { return c.channel == label; });
    if (!mapped && isMuscle(label)) channels.push_back({label, label});
  }
  if (channels.empty())
    throw InputError(emg.sourceFile, 0,
                     "none of its channels is named as a muscle of the solution: pair them with "
                     "--emg-map CHANNEL=MUSCLE,...");
  return channels;
}

std::vector<std::string> activationFigureMuscles(const std::vector<ReportFigure>& figures) {
  std::vector<std::string> muscles;
  for (const ReportFigure& f : figures)
    if (f.section == "activations") muscles.push_back(f.figure.title);
  return muscles;
}

void addEmgOverlays(std::vector<ReportFigure>& figures, const Table& emg,
                    const std::vector<EmgChannel>& channels) {
  for (const EmgChannel& c : channels)
    for (ReportFigure& f : figures) {
      if (f.section != "activations" || f.figure.title != c.muscle) continue;
      const PlotSeries& activation = f.figure.series.front();
      const double t0 = activation.x.front(), t1 = activation.x.back();
      const double peak = *std::max_element(activation.y.begin(), activation.y.end());
      const Eigen::Index j = emg.columnIndex(c.channel);
      std::vector<size_t> rows;
      double emgPeak = 0;
      size_t peakRow = 0;
      for (size_t i = 0; i < emg.time.size(); ++i)
        if (t0 <= emg.time[i] && emg.time[i] <= t1 && std::isfinite(emg.data(i, j))) {
          rows.push_back(i);
          if (emg.data(i, j) > emgPeak) {
            emgPeak = emg.data(i, j);
            peakRow = i;
          }
        }
      if (!(emgPeak > 0))
        throw InputError(emg.sourceFile, "channel '" + c.channel + "'",
                         "no positive value within the solution's time window");
      PlotSeries s{"EMG " + c.channel, {}, {}, PlotSeries::Style::Markers, "#555555", false};
      const size_t step = std::max<size_t>(1, rows.size() / 60);
      std::vector<size_t> shown;
      for (size_t k = 0; k < rows.size(); k += step) shown.push_back(rows[k]);
      if (!std::binary_search(shown.begin(), shown.end(), peakRow))  // the peak is always shown
        shown.insert(std::upper_bound(shown.begin(), shown.end(), peakRow), peakRow);
      for (const size_t i : shown) {
        s.x.push_back(emg.time[i]);
        s.y.push_back(emg.data(i, j) * peak / emgPeak);
      }
      f.figure.series.push_back(std::move(s));
    }
}

}  // namespace musco

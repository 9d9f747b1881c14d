#include "inverse/emg_reference.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "common/error.hpp"
#include "io/table_reader.hpp"
#include "signal/lowpass_filter.hpp"

namespace musco {
namespace {

std::string listOf(const std::vector<std::string>& names, size_t most = 12) {
  std::string text;
  for (size_t i = 0; i < names.size() && i < most; ++i) text += (i ? ", " : "") + names[i];
  if (names.size() > most) text += fmt::format(" and {} more", names.size() - most);
  return text;
}

struct MapEntry {
  std::string channel;
  std::vector<std::string> muscles;
};

/// "CHANNEL=M1+M2" → {CHANNEL, {M1, M2}}.
MapEntry parseEntry(const std::string& entry) {
  const size_t eq = entry.find('=');
  MapEntry e;
  if (eq != std::string::npos) {
    e.channel = entry.substr(0, eq);
    std::string rest = entry.substr(eq + 1);
    size_t start = 0;
    while (true) {
      const size_t plus = rest.find('+', start);
      e.muscles.push_back(rest.substr(start, plus - start));
      if (plus == std::string::npos) break;
      start = plus + 1;
    }
  }
  const bool empty = std::any_of(e.muscles.begin(), e.muscles.end(),
                                 [](const std::string& m) { return m.empty(); });
  if (eq == std::string::npos || e.channel.empty() || e.muscles.empty() || empty)
    throw InputError(fmt::format(
        "--emg-map entry '{}': expected CHANNEL=MUSCLE or CHANNEL=MUSCLE+MUSCLE… (an EMG "
        "column, then the muscles it drives)",
        entry));
  return e;
}

int muscleIndex(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

/// Linear interpolation of column `j` of `data` (rows at `time`, increasing) at t, inside.
double interpolate(const std::vector<double>& time, const Eigen::MatrixXd& data, Eigen::Index j,
                   double t) {
  const auto upper = std::upper_bound(time.begin(), time.end(), t);
  if (upper == time.begin()) return data(0, j);
  if (upper == time.end()) return data(data.rows() - 1, j);
  const auto i = static_cast<Eigen::Index>(upper - time.begin());
  const double t0 = time[i - 1], t1 = time[i];
  const double w = (t - t0) / (t1 - t0);
  return (1.0 - w) * data(i - 1, j) + w * data(i, j);
}

}  // namespace

EmgReference loadEmgReference(const EmgOptions& o, const std::vector<std::string>& muscleNames,
                              const std::vector<double>& gridTimes) {
  MUSCO_ASSERT(!gridTimes.empty());
  EmgReference ref;
  ref.file = o.file;
  const Table table = readTable(o.file);
  if (table.numRows() < 2)
    throw InputError(o.file, 0, "has fewer than 2 rows: expected an EMG envelope over time");

  // 1. Channels and their muscles, in the table's column order.
  std::map<std::string, std::vector<std::string>> map;
  if (o.map.empty()) {
    std::vector<std::string> unknown;
    for (const std::string& label : table.labels)
      if (muscleIndex(muscleNames, label) < 0)
        unknown.push_back(label);
      else
        map[label] = {label};
    if (!unknown.empty())
      throw InputError(
          o.file, "column '" + unknown.front() + "'",
          fmt::format("{} column(s) name no muscle of the model ({}): map them with --emg-map "
                      "CHANNEL=MUSCLE[+MUSCLE…] (setup file: an [emg-map] table)",
                      unknown.size(), listOf(unknown)));
  } else {
    for (const std::string& entry : o.map) {
      MapEntry e = parseEntry(entry);
      if (!table.findColumn(e.channel))
        throw InputError(o.file, "column '" + e.channel + "'",
                         fmt::format("named by --emg-map but not in the table: expected one of "
                                     "its columns ({})",
                                     listOf(table.labels)));
      if (map.count(e.channel))
        throw InputError(fmt::format("--emg-map: channel '{}' is mapped twice", e.channel));
      map[e.channel] = std::move(e.muscles);
    }
  }
  std::map<int, std::string> drivenBy;
  for (Eigen::Index j = 0; j < table.numColumns(); ++j) {
    const auto it = map.find(table.labels[j]);
    if (it == map.end()) continue;
    TrackedEmgChannel channel;
    channel.name = it->first;
    for (const std::string& muscle : it->second) {
      const int m = muscleIndex(muscleNames, muscle);
      if (m < 0)
        throw InputError(fmt::format(
            "--emg-map: channel '{}' names muscle '{}', which the model (after its edits) does "
            "not have: expected one of {}",
            channel.name, muscle, listOf(muscleNames)));
      if (drivenBy.count(m))
        throw InputError(
            fmt::format("--emg-map: muscle '{}' is driven by channels '{}' and '{}': "
                        "expected one channel per muscle",
                        muscle, drivenBy[m], channel.name));
      drivenBy[m] = channel.name;
      channel.muscles.push_back(m);
    }
    ref.channels.push_back(std::move(channel));
  }

  // 2. The window inside the data.
  const double t0 = gridTimes.front(), t1 = gridTimes.back();
  constexpr double kSlack = 1e-9;
  if (t0 < table.time.front() - kSlack || t1 > table.time.back() + kSlack)
    throw InputError(o.file, 0,
                     fmt::format("the EMG covers [{}, {}] s but the window is [{}, {}] s: "
                                 "expected EMG over the whole window",
                                 table.time.front(), table.time.back(), t0, t1));

  // 3. The mapped columns, checked and filtered.
  Eigen::MatrixXd columns(table.numRows(), static_cast<Eigen::Index>(ref.channels.size()));
  for (size_t c = 0; c < ref.channels.size(); ++c) {
    const Eigen::Index j = table.columnIndex(ref.channels[c].name);
    for (Eigen::Index k = 0; k < table.numRows(); ++k)
      if (!std::isfinite(table.data(k, j)))
        throw InputError(o.file, "column '" + ref.channels[c].name + "'",
                         fmt::format("value at t = {} s is not finite", table.time[k]));
    columns.col(static_cast<Eigen::Index>(c)) = table.data.col(j);
  }
  std::vector<double> time = table.time;
  if (o.filterHz > 0) {
    FilteredSignal filtered = lowpassOpenSim(table.time, columns, o.filterHz);
    time = std::move(filtered.time);
    columns = std::move(filtered.data);
  }

  // 4. Onto the grid.
  for (size_t c = 0; c < ref.channels.size(); ++c) {
    ref.channels[c].values.resize(gridTimes.size());
    for (size_t k = 0; k < gridTimes.size(); ++k)
      ref.channels[c].values[k] =
          interpolate(time, columns, static_cast<Eigen::Index>(c), gridTimes[k]);
  }
  return ref;
}

double emgCorrelation(const TrackedEmgChannel& channel, const Eigen::MatrixXd& excitations) {
  double n = 0, se = 0, sr = 0, see = 0, srr = 0, ser = 0;
  for (int m : channel.muscles)
    for (Eigen::Index k = 0; k < excitations.rows(); ++k) {
      const double e = excitations(k, m), r = channel.values[static_cast<size_t>(k)];
      n += 1;
      se += e;
      sr += r;
      see += e * e;
      srr += r * r;
      ser += e * r;
    }
  const double cov = ser - se * sr / n, ve = see - se * se / n, vr = srr - sr * sr / n;
  if (!(ve > 0) || !(vr > 0)) return std::nan("");
  return cov / std::sqrt(ve * vr);
}

}  // namespace musco

#include "calibrate/fiber_length_targets.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "io/table_reader.hpp"

namespace musco {

std::vector<FiberLengthTarget> loadFiberLengthTargets(const std::string& file,
                                                      const std::vector<std::string>& muscleNames,
                                                      const std::vector<double>& gridTimes) {
  const Table table = readTable(file);
  if (table.numRows() < 2)
    throw InputError(file, 0, "has fewer than 2 rows: expected fiber lengths over time");
  const double t0 = gridTimes.front(), t1 = gridTimes.back();
  if (table.time.front() > t0 + 1e-9 || table.time.back() < t1 - 1e-9)
    throw InputError(file, 0,
                     fmt::format("the fiber lengths cover [{}, {}] s but the trial's window is "
                                 "[{}, {}] s: expected samples over the whole window",
                                 table.time.front(), table.time.back(), t0, t1));
  std::vector<FiberLengthTarget> targets;
  for (Eigen::Index c = 0; c < table.numColumns(); ++c) {
    const std::string& label = table.labels[c];
    const auto it = std::find(muscleNames.begin(), muscleNames.end(), label);
    if (it == muscleNames.end())
      throw InputError(file, "column '" + label + "'",
                       "names no muscle of the problem: expected a muscle's name");
    for (Eigen::Index k = 0; k < table.numRows(); ++k)
      if (!std::isfinite(table.data(k, c)) || !(table.data(k, c) > 0))
        throw InputError(file, "column '" + label + "'",
                         fmt::format("value {} at t = {} s: expected a fiber length > 0 (m)",
                                     table.data(k, c), table.time[k]));
    FiberLengthTarget t;
    t.muscle = static_cast<int>(it - muscleNames.begin());
    size_t i = 0;
    for (double time : gridTimes) {
      while (i + 2 < table.time.size() && table.time[i + 1] < time) ++i;
      const double a = table.time[i], b = table.time[i + 1];
      const double w = b > a ? std::clamp((time - a) / (b - a), 0.0, 1.0) : 0.0;
      t.values.push_back((1 - w) * table.data(static_cast<Eigen::Index>(i), c) +
                         w * table.data(static_cast<Eigen::Index>(i + 1), c));
    }
    targets.push_back(std::move(t));
  }
  return targets;
}

}  // namespace musco

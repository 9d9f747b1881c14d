#include "model/kinematics_columns.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"
#include "io/labels.hpp"
#include "model/coupled_coordinates.hpp"
#include "signal/lowpass_filter.hpp"

namespace musco {

namespace {
/// At most 20 names, then a count: a table of 10^6 columns must not make a 10 MB message.
std::string joinQuoted(const std::vector<std::string>& names) {
  constexpr std::size_t kShown = 20;
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < kShown; ++i)
    out += (out.empty() ? "'" : ", '") + names[i] + "'";
  if (names.size() > kShown) out += " and " + std::to_string(names.size() - kShown) + " more";
  return out;
}
/// No coordinate of a musculoskeletal motion comes near 10^4 (rad, degrees or m); values like
/// 1e290 are corrupt data, and their spline derivatives overflow to inf inside Simbody.
constexpr double kMaxCoordinateMagnitude = 1e4;

/// The table reader keeps NaN cells (a column nobody reads may hold them); a coordinate column
/// that is read must be finite.
void checkCoordinateMagnitudes(const Table& table, int column) {
  for (Eigen::Index i = 0; i < table.numRows(); ++i) {
    const double v = table.data(i, column);
    if (std::abs(v) <= kMaxCoordinateMagnitude) continue;
    throw InputError(
        table.sourceFile, "column '" + table.labels[column] + "'",
        std::isfinite(v)
            ? fmt::format("value {:g} at time {:g}: expected a coordinate of "
                          "magnitude at most {:g} (rad, degrees or m)",
                          v, table.time[i], kMaxCoordinateMagnitude)
            : fmt::format("value {} at time {:g}: expected a finite number", v, table.time[i]));
  }
}

}  // namespace

CoordinateColumns matchCoordinateColumns(const Table& table, const ModelSpec& spec,
                                         bool allowExtraColumns) {
  const CoordinateCouplers couplers(spec);
  const int n = static_cast<int>(spec.coordinates.size());
  CoordinateColumns out;
  out.source.assign(n, CoordinateColumns::Source::Column);
  out.column.assign(n, -1);
  std::vector<bool> used(table.labels.size(), false);
  std::vector<std::string> missing;
  for (int k = 0; k < n; ++k) {
    const CoordinateSpec& c = spec.coordinates[k];
    const auto column = findCoordinateColumn(table, c.name);
    if (column) used[*column] = true;
    if (couplers.isDependent(k)) {
      out.source[k] = CoordinateColumns::Source::Coupler;
    } else if (column) {
      out.column[k] = static_cast<int>(*column);
    } else if (c.locked) {
      out.source[k] = CoordinateColumns::Source::Default;
    } else {
      missing.push_back(c.name);
    }
  }
  if (!missing.empty())
    throw InputError(table.sourceFile, 0,
                     "no column for coordinate" + std::string(missing.size() > 1 ? "s " : " ") +
                         joinQuoted(missing) + " of model '" + spec.name +
                         "' (expected a column labelled with the coordinate name or "
                         "/jointset/<joint>/<coordinate>/value)");
  std::vector<std::string> extra;
  for (std::size_t j = 0; j < used.size(); ++j)
    if (!used[j]) extra.push_back(table.labels[j]);
  for (int k = 0; k < n; ++k)
    if (out.source[k] == CoordinateColumns::Source::Coupler) {
      if (const auto column = findCoordinateColumn(table, spec.coordinates[k].name))
        out.ignored.push_back(table.labels[*column]);
    }
  if (!extra.empty() && !allowExtraColumns)
    throw InputError(table.sourceFile, 0,
                     std::to_string(extra.size()) + " column" + (extra.size() > 1 ? "s" : "") +
                         " match no coordinate of model '" + spec.name + "': " + joinQuoted(extra) +
                         " (use --allow-extra-columns to ignore)");
  out.ignored.insert(out.ignored.end(), extra.begin(), extra.end());
  return out;
}

Table extractCoordinateTable(const Table& coordinates, const ModelSpec& spec,
                             const CoordinateColumns& columns, const std::vector<int>& read,
                             double lowpassCutoffHz) {
  Table table;
  table.sourceFile = coordinates.sourceFile;
  table.inDegrees = coordinates.inDegrees;
  table.time = coordinates.time;
  table.data.resize(coordinates.numRows(), static_cast<Eigen::Index>(read.size()));
  for (std::size_t j = 0; j < read.size(); ++j) {
    checkCoordinateMagnitudes(coordinates, columns.column[read[j]]);
    table.labels.push_back(spec.coordinates[read[j]].name);
    table.data.col(static_cast<Eigen::Index>(j)) = coordinates.data.col(columns.column[read[j]]);
  }
  if (lowpassCutoffHz > 0) {
    FilteredSignal filtered = lowpassOpenSim(table.time, table.data, lowpassCutoffHz);
    table.time = std::move(filtered.time);
    table.data = std::move(filtered.data);
  }
  convertDegreesToRadians(table, [&spec](const std::string& name) {
    for (const CoordinateSpec& c : spec.coordinates)
      if (c.name == name) return c.motionType == CoordinateSpec::MotionType::Rotational;
    return false;
  });
  return table;
}

}  // namespace musco

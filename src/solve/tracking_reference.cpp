#include "solve/tracking_reference.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "io/labels.hpp"
#include "io/table_reader.hpp"
#include "signal/spline.hpp"

namespace musco {
namespace {

/// The state column (in z) a reference label names, or −1.
int stateColumn(const SolveModel& m, const std::string& label) {
  for (size_t s = 0; s < m.stateNames.size(); ++s)
    if (m.stateNames[s] == label) return static_cast<int>(s);
  for (size_t i = 0; i < m.coordinates.size(); ++i)
    if (isCoordinateValueLabel(label, m.spec.coordinates[m.coordinates[i]].name))
      return static_cast<int>(2 * i);
  return -1;
}

}  // namespace

TrackingReference calcTrackingReference(const GoalEntry& goal, const ProblemFile& p,
                                        const SolveModel& m, const std::vector<double>& times) {
  Table table = readTable(goal.reference);
  convertDegreesToRadians(table, [&m](const std::string& name) {
    for (const CoordinateSpec& c : m.spec.coordinates)
      if (c.name == name) return c.motionType == CoordinateSpec::MotionType::Rotational;
    return false;
  });
  TrackingReference r;
  std::vector<Eigen::Index> used;  // the table's columns tracked
  for (Eigen::Index j = 0; j < table.numColumns(); ++j) {
    const std::string& label = table.labels[static_cast<size_t>(j)];
    const int column = stateColumn(m, label);
    if (column < 0 && goal.allowUnusedColumns) continue;
    if (column < 0)
      throw InputError(goal.reference, "column '" + label + "'",
                       "names no state of the problem (expected /jointset/<joint>/<coordinate>/"
                       "value or speed of an unlocked coordinate, or a coordinate's name; "
                       "allow-unused-columns = true ignores such columns)");
    for (int c : r.columns)
      if (c == column)
        throw InputError(goal.reference, "column '" + label + "'",
                         "names the state '" + m.stateNames[column] + "' a second time");
    r.columns.push_back(column);
    r.weights.push_back(1.0);
    used.push_back(j);
  }
  if (used.empty())
    throw InputError(goal.reference, 0, "has no column naming a state of the problem");
  for (const auto& [name, weight] : goal.weights) {
    bool found = false;
    for (size_t j = 0; j < used.size(); ++j)
      if (table.labels[static_cast<size_t>(used[j])] == name ||
          m.stateNames[r.columns[j]] == name) {
        r.weights[j] = weight;
        found = true;
      }
    if (!found)
      throw InputError(
          p.file, goal.weightsWhere.line,
          goal.weightsWhere.key + ": '" + name + "' names no column of " + goal.reference);
  }
  if (table.numRows() < 2 || times.front() < table.time.front() - 1e-9 ||
      times.back() > table.time.back() + 1e-9)
    throw InputError(
        goal.reference, 0,
        fmt::format("covers [{}, {}] s but the problem's window is [{}, {}] s", table.time.front(),
                    table.time.back(), times.front(), times.back()));
  Eigen::MatrixXd data(table.numRows(), static_cast<Eigen::Index>(used.size()));
  for (size_t j = 0; j < used.size(); ++j)
    data.col(static_cast<Eigen::Index>(j)) = table.data.col(used[j]);
  const SplineSet splines(interpolatingDegree(5, static_cast<int>(table.numRows())), table.time,
                          data, goal.reference);
  r.values.resize(static_cast<Eigen::Index>(times.size()), data.cols());
  Eigen::VectorXd row(data.cols());
  for (size_t k = 0; k < times.size(); ++k) {
    splines.calcDerivatives(0, times[k], row);
    r.values.row(static_cast<Eigen::Index>(k)) = row.transpose();
  }
  return r;
}

}  // namespace musco

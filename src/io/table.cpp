#include "io/table.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace musco {

const char* toString(TableDialect dialect) {
  switch (dialect) {
    case TableDialect::StorageV1:
      return "Storage v1";
    case TableDialect::StoV3:
      return "STO v3";
    case TableDialect::Legacy:
      return "legacy SIMM .mot (no version line)";
  }
  return "unknown";
}

std::optional<Eigen::Index> Table::findColumn(const std::string& label) const {
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it == labels.end()) return std::nullopt;
  return static_cast<Eigen::Index>(it - labels.begin());
}

Eigen::Index Table::columnIndex(const std::string& label) const {
  if (auto index = findColumn(label)) return *index;
  throw InputError(sourceFile.empty() ? name : sourceFile, 0,
                   "no column labelled '" + label + "' (the table has " +
                       std::to_string(labels.size()) + " columns besides time)");
}

Eigen::VectorXd Table::column(const std::string& label) const {
  return data.col(columnIndex(label));
}

std::optional<std::string> Table::metadataValue(const std::string& key) const {
  for (const auto& [k, v] : metadata)
    if (k == key) return v;
  return std::nullopt;
}

TimeSampling Table::sampling() const {
  TimeSampling s;
  if (time.size() < 2) return s;
  s.minStep = time[1] - time[0];
  s.maxStep = s.minStep;
  for (size_t i = 1; i + 1 < time.size(); ++i) {
    const double step = time[i + 1] - time[i];
    s.minStep = std::min(s.minStep, step);
    s.maxStep = std::max(s.maxStep, step);
  }
  s.meanStep = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  return s;
}

bool Table::isUniform(double relativeTolerance) const {
  if (time.size() < 2) return true;
  const TimeSampling s = sampling();
  return s.maxStep - s.minStep <= relativeTolerance * s.meanStep;
}

void Table::checkConsistent() const {
  if (data.rows() != numRows() || data.cols() != numColumns())
    throw Error("table '" + name + "': data is " + std::to_string(data.rows()) + "x" +
                std::to_string(data.cols()) + " but there are " + std::to_string(time.size()) +
                " times and " + std::to_string(labels.size()) + " labels");
}

}  // namespace musco

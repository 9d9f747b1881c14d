#include "io/labels.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {

namespace {

template <typename Predicate>
std::optional<Eigen::Index> findUnique(const Table& table, const std::string& what,
                                       Predicate matches) {
  std::optional<Eigen::Index> found;
  for (Eigen::Index j = 0; j < table.numColumns(); ++j) {
    if (!matches(table.labels[static_cast<size_t>(j)])) continue;
    if (found)
      throw InputError(table.sourceFile, 0,
                       "columns '" + table.labels[static_cast<size_t>(*found)] + "' and '" +
                           table.labels[static_cast<size_t>(j)] + "' both hold " + what +
                           ": expected exactly one");
    found = j;
  }
  return found;
}

}  // namespace

ParsedLabel parseLabel(const std::string& label) {
  ParsedLabel parsed;
  const size_t bar = label.find('|');
  const std::string component = label.substr(0, bar);
  if (bar != std::string::npos) parsed.output = label.substr(bar + 1);
  size_t b = 0;
  for (size_t i = 0; i <= component.size(); ++i) {
    if (i == component.size() || component[i] == '/') {
      if (i > b) parsed.path.push_back(component.substr(b, i - b));
      b = i + 1;
    }
  }
  return parsed;
}

std::vector<std::string> coordinateNameCandidates(const std::string& label) {
  std::vector<std::string> names{label};
  const ParsedLabel parsed = parseLabel(label);
  const auto add = [&names](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  const size_t n = parsed.path.size();
  if (n >= 1) add(parsed.path[n - 1]);
  if (n >= 2) add(parsed.path[n - 2]);
  return names;
}

bool isCoordinateValueLabel(const std::string& label, const std::string& coordinate) {
  if (label == coordinate) return true;
  const ParsedLabel p = parseLabel(label);
  const size_t n = p.path.size();
  if (n == 0) return false;
  if (!p.output.empty()) return p.output == "value" && p.path.back() == coordinate;
  if (n >= 2 && p.path[n - 1] == "value" && p.path[n - 2] == coordinate) return true;
  return n >= 2 && p.path.back() == coordinate;
}

std::optional<Eigen::Index> findCoordinateColumn(const Table& table,
                                                 const std::string& coordinate) {
  if (auto exact = table.findColumn(coordinate)) return exact;
  return findUnique(
      table, "the value of coordinate '" + coordinate + "'",
      [&](const std::string& label) { return isCoordinateValueLabel(label, coordinate); });
}

bool isComponentOutputLabel(const std::string& label, const std::string& component,
                            const std::string& output, bool acceptBareName) {
  if (acceptBareName && label == component) return true;
  const ParsedLabel p = parseLabel(label);
  const size_t n = p.path.size();
  if (!p.output.empty()) return n >= 1 && p.output == output && p.path.back() == component;
  return n >= 2 && p.path[n - 1] == output && p.path[n - 2] == component;
}

std::optional<Eigen::Index> findComponentOutputColumn(const Table& table,
                                                      const std::string& component,
                                                      const std::string& output,
                                                      bool acceptBareName) {
  return findUnique(table, "output '" + output + "' of '" + component + "'",
                    [&](const std::string& label) {
                      return isComponentOutputLabel(label, component, output, acceptBareName);
                    });
}

int convertDegreesToRadians(Table& table,
                            const std::function<bool(const std::string&)>& isRotationalCoordinate) {
  if (!table.inDegrees) return 0;
  table.checkConsistent();
  int converted = 0;
  for (Eigen::Index j = 0; j < table.numColumns(); ++j) {
    const auto names = coordinateNameCandidates(table.labels[static_cast<size_t>(j)]);
    if (std::any_of(names.begin(), names.end(), isRotationalCoordinate)) {
      table.data.col(j) *= M_PI / 180.0;
      ++converted;
    }
  }
  table.inDegrees = false;
  return converted;
}

}  // namespace musco

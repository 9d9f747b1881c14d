#include "io/table_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/error.hpp"
#include "common/log.hpp"
#include "io/text.hpp"

namespace musco {

using internal::lowercase;
using internal::trim;

namespace {

bool isSimmKeyword(std::string_view word) {
  return word == "name" || word == "datacolumns" || word == "datarows" || word == "range";
}

bool parseYesNo(std::string_view value, bool& out) {
  const std::string v = lowercase(value);
  if (v == "yes" || v == "true" || v == "1") return out = true, true;
  if (v == "no" || v == "false" || v == "0") return out = false, true;
  return false;
}

std::string quoted(std::string_view s) {
  constexpr size_t kMax = 40;
  if (s.size() > kMax) return "'" + std::string(s.substr(0, kMax)) + "...'";
  return "'" + std::string(s) + "'";
}

// Reads the header lines [0, endLine) into the table; returns nothing, throws on bad values.
void parseHeader(const std::vector<std::string_view>& lines, size_t endLine,
                 const std::string& path, Table& table) {
  bool sawVersion = false, sawInDegrees = false;
  bool first = true;
  for (size_t i = 0; i < endLine; ++i) {
    const std::string_view line = trim(lines[i]);
    const int lineNumber = static_cast<int>(i) + 1;
    if (line.empty()) continue;
    const bool isFirst = first;
    first = false;
    const size_t eq = line.find('=');
    if (eq != std::string_view::npos) {
      const std::string key(trim(line.substr(0, eq)));
      const std::string value(trim(line.substr(eq + 1)));
      table.metadata.emplace_back(key, value);
      if (key == "version") {
        sawVersion = true;
        table.dialect = value == "1" ? TableDialect::StorageV1 : TableDialect::StoV3;
      } else if (key == "inDegrees") {
        if (!parseYesNo(value, table.inDegrees))
          throw InputError(path, lineNumber,
                           "inDegrees: expected yes or no, found " + quoted(value));
        sawInDegrees = true;
      }
      continue;
    }
    const auto words = internal::splitWhitespace(line);
    if (!sawVersion && isSimmKeyword(words[0])) {
      const std::string rest(trim(line.substr(words[0].size())));
      if (words[0] == "name")
        table.name = rest;
      else
        table.metadata.emplace_back(std::string(words[0]), rest);
      continue;
    }
    if (isFirst) table.name = std::string(line);
    // Any other line is free text (Storage v1 comments): ignored.
  }
  if (!sawVersion) table.dialect = TableDialect::Legacy;
  if (!sawInDegrees) table.inDegrees = !sawVersion;
}

std::vector<std::string> parseLabels(std::string_view line, const std::string& path,
                                     int lineNumber) {
  std::vector<std::string> labels;
  if (line.find('\t') != std::string_view::npos) {
    for (std::string_view field : internal::split(line, '\t')) labels.emplace_back(trim(field));
    while (!labels.empty() && labels.back().empty()) labels.pop_back();
  } else {
    for (std::string_view field : internal::splitWhitespace(line)) labels.emplace_back(field);
  }
  if (labels.empty() || lowercase(labels[0]) != "time") {
    double number = 0.0;
    const auto fields = internal::splitWhitespace(line);
    const bool numeric = !fields.empty() && internal::parseDouble(fields[0], number);
    throw InputError(path, lineNumber,
                     std::string("expected the column label line (tab separated, starting with "
                                 "'time') after endheader, found ") +
                         (numeric ? "a row of numbers" : quoted(trim(line))));
  }
  std::unordered_map<std::string, size_t> seen;
  for (size_t j = 0; j < labels.size(); ++j) {
    if (labels[j].empty())
      throw InputError(path, lineNumber,
                       fmt::format("column {} has an empty label: expected a name", j + 1));
    const auto [it, inserted] = seen.emplace(labels[j], j);
    if (!inserted)
      throw InputError(path, lineNumber,
                       fmt::format("duplicate column label '{}' (columns {} and {})", labels[j],
                                   it->second + 1, j + 1));
  }
  return labels;
}

}  // namespace

Table parseTable(const std::string& text, const std::string& path) {
  const std::vector<std::string_view> lines = internal::splitLines(text);
  size_t endLine = lines.size();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (trim(lines[i]) == "endheader") {
      endLine = i;
      break;
    }
  }
  if (endLine == lines.size())
    throw InputError(path, 0,
                     fmt::format("no 'endheader' line in {} lines: expected a header ending with "
                                 "a line reading endheader",
                                 lines.size()));

  Table table;
  table.sourceFile = path;
  parseHeader(lines, endLine, path, table);

  size_t labelLine = endLine + 1;
  while (labelLine < lines.size() && trim(lines[labelLine]).empty()) ++labelLine;
  if (labelLine == lines.size())
    throw InputError(path, static_cast<int>(endLine) + 1,
                     "no column label line after endheader: expected a tab-separated line "
                     "starting with 'time'");
  std::vector<std::string> allLabels =
      parseLabels(lines[labelLine], path, static_cast<int>(labelLine) + 1);
  const size_t width = allLabels.size();

  std::vector<double> values;
  std::vector<std::string_view> fields;
  std::vector<double> row(width);
  int previousLine = 0;
  for (size_t i = labelLine + 1; i < lines.size(); ++i) {
    const int lineNumber = static_cast<int>(i) + 1;
    fields = internal::splitWhitespace(lines[i]);
    if (fields.empty()) continue;
    if (fields.size() != width)
      throw InputError(
          path, lineNumber,
          fmt::format("expected {} values (one per column label), found {}", width, fields.size()));
    for (size_t j = 0; j < width; ++j) {
      double v = 0.0;
      if (!internal::parseDouble(fields[j], v))
        throw InputError(path, lineNumber,
                         fmt::format("column '{}': expected a number, found {}", allLabels[j],
                                     quoted(fields[j])));
      if (j == 0 && !std::isfinite(v))
        throw InputError(path, lineNumber,
                         "time: expected a finite number, found " + quoted(fields[0]));
      row[j] = v;
    }
    if (!table.time.empty() && !(row[0] > table.time.back())) {
      // OpenSim's analyses sometimes repeat the last frame (same time, same values); Storage
      // accepts that, so we drop an exact repeat. Anything else is an error.
      const bool repeat = row[0] == table.time.back() &&
                          std::equal(row.begin() + 1, row.end(), values.end() - (width - 1));
      if (!repeat)
        throw InputError(path, lineNumber,
                         fmt::format("time {} is not after the previous row's time {} (line "
                                     "{}): expected strictly increasing times",
                                     fields[0], table.time.back(), previousLine));
      warning("{}:{}: row repeats the previous row (time {}): dropped", path, lineNumber,
              fields[0]);
      continue;
    }
    table.time.push_back(row[0]);
    values.insert(values.end(), row.begin() + 1, row.end());
    previousLine = lineNumber;
  }
  if (table.time.empty())
    throw InputError(path, static_cast<int>(labelLine) + 1,
                     "no data rows after the column labels: expected at least one row");

  table.labels.assign(allLabels.begin() + 1, allLabels.end());
  const Eigen::Index rows = table.numRows(), cols = table.numColumns();
  table.data =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values.data(), rows, cols);
  return table;
}

Table readTable(const std::string& path) {
  return parseTable(internal::readFile(path, "table file"), path);
}

}  // namespace musco

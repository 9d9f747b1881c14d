#include "io/table_writer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace musco {

namespace {

namespace fs = std::filesystem;

void appendNumber(std::string& out, double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  MUSCO_ASSERT(ec == std::errc());
  out.append(buffer, end);
}

void checkText(const std::string& s, const char* what) {
  if (s.find_first_of("\t\r\n") != std::string::npos)
    throw Error(std::string("cannot write table: ") + what + " '" + s +
                "' contains a tab or line break");
}

}  // namespace

std::string formatTable(const Table& table) {
  table.checkConsistent();
  const std::set<std::string> replaced = {"DataType", "version",   "OpenSimVersion", "inDegrees",
                                          "nRows",    "nColumns",  "datarows",       "datacolumns",
                                          "range",    "endheader", "musco_version"};
  for (size_t i = 0; i < table.time.size(); ++i)
    if (!std::isfinite(table.time[i]) || (i > 0 && !(table.time[i] > table.time[i - 1])))
      throw Error("cannot write table '" + table.name + "': time must be finite and strictly " +
                  "increasing (row " + std::to_string(i + 1) + ")");
  std::string out;
  checkText(table.name, "table name");
  // A name that would read back as metadata or as the end of the header is left out.
  if (!table.name.empty() && table.name.find('=') == std::string::npos && table.name != "endheader")
    out += table.name + "\n";
  out += "DataType=double\nversion=3\nOpenSimVersion=4.5\n";
  out += std::string("inDegrees=") + (table.inDegrees ? "yes" : "no") + "\n";
  for (const auto& [key, value] : table.metadata) {
    if (replaced.count(key)) continue;
    checkText(key, "metadata key");
    checkText(value, "metadata value");
    if (key.empty() || key.find('=') != std::string::npos)
      throw Error("cannot write table: invalid metadata key '" + key + "'");
    out += key + "=" + value + "\n";
  }
  out += std::string("musco_version=") + MUSCO_VERSION + "\n";
  out += "endheader\ntime";
  for (const std::string& label : table.labels) {
    checkText(label, "column label");
    out += "\t" + label;
  }
  out += "\n";
  out.reserve(out.size() + static_cast<size_t>(table.numRows() * (table.numColumns() + 1) * 20));
  for (Eigen::Index i = 0; i < table.numRows(); ++i) {
    appendNumber(out, table.time[static_cast<size_t>(i)]);
    for (Eigen::Index j = 0; j < table.numColumns(); ++j) {
      out += '\t';
      appendNumber(out, table.data(i, j));
    }
    out += '\n';
  }
  return out;
}

void writeTable(const std::string& path, const Table& table) {
  writeFileAtomically(path, formatTable(table));
}

}  // namespace musco

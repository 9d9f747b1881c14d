#pragma once
// Numeric rows of a sample .mot/.sto file, for the signal tests (which do not link io/).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace musco::test {

/// Numeric rows after `endheader` and the label line. A test helper, not a table reader.
inline std::vector<std::vector<double>> readNumericRows(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  while (std::getline(in, line) && line.find("endheader") == std::string::npos) {
  }
  std::getline(in, line);  // column labels
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> row;
    for (double v; s >> v;) row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

}  // namespace musco::test

#pragma once
// Hostile-input cases for the command line (tests/cli/hostile_*_test.cpp): each case writes its
// files into a fresh folder, runs one musco command on them, and expects exit code 2 with a
// message naming the offending file (with a line number when `line` is set) and every text in
// `mentions`, and no file written besides the case's own inputs.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace musco::test {

struct HostileCase {
  std::string name;  ///< a gtest name: letters, digits and underscores
  std::vector<std::pair<std::string, std::string>> files;  ///< name → content, in the folder
  /// Arguments after `musco`; "{dir}" is the case's folder, "{src}" the source tree.
  std::string arguments;
  /// The file the message must name ("{dir}/…" or "{src}/…"); empty for a command-line option,
  /// which `mentions` then names.
  std::string file;
  bool line = false;                  ///< the message must give `file:N:` with N > 0
  std::vector<std::string> mentions;  ///< further texts the message must contain
};

inline void PrintTo(const HostileCase& c, std::ostream* os) { *os << c.name; }

class Hostile : public testing::TestWithParam<HostileCase> {};

inline std::string hostileName(const testing::TestParamInfo<HostileCase>& info) {
  return info.param.name;
}

}  // namespace musco::test

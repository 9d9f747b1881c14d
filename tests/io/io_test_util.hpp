#pragma once
// Test helpers for io: a temporary folder, file writing, an independent count of a table
// file's data rows, and a check that a call throws InputError with given message parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace musco::test {

class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "musco-io-test-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    return names;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline std::string sourcePath(const std::string& relative) {
  return std::string(MUSCO_SOURCE_DIR) + "/" + relative;
}

/// Every .sto and .mot file under data/, sorted.
inline std::vector<std::string> sampleTables() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(sourcePath("data"))) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".sto" || ext == ".mot") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

/// What a table file holds, read by the simplest possible independent parse: the rows are
/// the non-blank lines after the line that follows "endheader", less exact repeats of the
/// previous line's values; their first token is time.
struct RawTableFacts {
  int rows = 0;
  int labels = 0;  ///< tab-separated non-empty labels, time included
  double firstTime = 0.0, lastTime = 0.0;
  std::vector<std::string> lastRow;
};

inline RawTableFacts rawTableFacts(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  RawTableFacts facts;
  bool header = true, labelsNext = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string first;
    if (header) {
      if (words >> first && first == "endheader") header = false, labelsNext = true;
      continue;
    }
    if (labelsNext) {
      std::istringstream fields(line);
      std::string field;
      while (std::getline(fields, field, '\t'))
        if (field.find_first_not_of(" ") != std::string::npos) ++facts.labels;
      labelsNext = false;
      continue;
    }
    if (!(words >> first)) continue;
    std::vector<std::string> row{first};
    std::string w;
    while (words >> w) row.push_back(w);
    // An exact repeat of the previous row (same text) is dropped by the reader.
    if (facts.rows > 0 && row == facts.lastRow) continue;
    const double t = std::strtod(first.c_str(), nullptr);
    if (facts.rows == 0) facts.firstTime = t;
    facts.lastTime = t;
    ++facts.rows;
    facts.lastRow = row;
  }
  return facts;
}

}  // namespace musco::test

/// Expects `statement` to throw musco::InputError whose message contains every string of
/// `parts` (a braced list); prints the message.
#define EXPECT_INPUT_ERROR(statement, ...)                                 \
  do {                                                                     \
    try {                                                                  \
      statement;                                                           \
      ADD_FAILURE() << "no InputError thrown by " #statement;              \
    } catch (const musco::InputError& e) {                                 \
      const std::string message = e.what();                                \
      std::cout << "  message: " << message << "\n";                       \
      for (const std::string& part : std::vector<std::string> __VA_ARGS__) \
        EXPECT_NE(message.find(part), std::string::npos)                   \
            << "message '" << message << "' lacks '" << part << "'";       \
    }                                                                      \
  } while (0)

#pragma once
// Helpers for the .osim reader tests: sample paths, independent text counts, temp files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "io/model_spec.hpp"

namespace musco::test {

inline std::string samplePath(const std::string& rel) {
  return std::string(MUSCO_SOURCE_DIR) + "/" + rel;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The file text after a 3.x top-level <defaults> block (whose objects are not model parts).
inline std::string modelText(const std::string& path) {
  std::string text = slurp(path);
  const std::size_t end = text.find("</defaults>");
  return end == std::string::npos ? text : text.substr(end);
}

inline int countOf(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

/// Writes `text` to a fresh file under the test temp dir and returns its path.
inline std::string writeTemp(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "musco_osim_tests";
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

/// The message of the InputError `f` throws, "" if it throws none.
inline std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

template <class T>
int indexOf(const std::vector<T>& v, const std::string& name) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].name == name) return static_cast<int>(i);
  return -1;
}

template <class T>
const T& named(const std::vector<T>& v, const std::string& name) {
  const int i = indexOf(v, name);
  if (i < 0) throw std::runtime_error("no element named " + name);
  return v[i];
}

}  // namespace musco::test

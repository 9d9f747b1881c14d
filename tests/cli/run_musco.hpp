#pragma once
// Runs the built `musco` executable (MUSCO_EXE) with arguments, capturing exit code, stdout and
// stderr, for the command-line tests. The captures go to a temporary folder of their own, so a
// test's output folder holds only what musco wrote there.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "../io/io_test_util.hpp"

namespace musco::test {

struct MuscoRun {
  int exitCode = -1;
  std::string out, err;
};

inline MuscoRun runMusco(const std::string& arguments) {
  TempDir dir;
  const std::string command = std::string("\"") + MUSCO_EXE + "\" " + arguments + " >\"" +
                              dir.file("out") + "\" 2>\"" + dir.file("err") + "\"";
  const int status = std::system(command.c_str());
  MuscoRun run;
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(dir.file("out"));
  run.err = slurp(dir.file("err"));
  return run;
}

/// The text of examples/NAME with its relative paths ("../models/…") made absolute, for a test's
/// own setup file in a temporary folder.
inline std::string exampleWithAbsolutePaths(const std::string& name) {
  std::string setup = slurp(sourcePath("examples/" + name));
  for (std::size_t at = setup.find("\"../"); at != std::string::npos; at = setup.find("\"../", at))
    setup.replace(at, 4, "\"" + sourcePath(""));
  return setup;
}

}  // namespace musco::test

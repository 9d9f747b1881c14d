#pragma once
// Helpers for the batch tests: a manifest in a temporary folder, its summary by job name, and a
// batch started in the background (to kill it mid-run).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <thread>

#include "../cli/run_musco.hpp"
#include "batch/job_record.hpp"

extern char** environ;

namespace musco::test {

/// The gait10dof18musc files, for jobs that run in a fraction of a second (`id`) or a few
/// (`inverse` on a short window).
inline std::string gaitModel() { return sourcePath("models/gait10dof18musc/subject01.osim"); }
inline std::string gaitKinematics() {
  return sourcePath("data/gait10dof18musc/subject01_walk_IK.mot");
}
inline std::string gaitLoads() { return sourcePath("data/gait10dof18musc/subject01_walk_grf.xml"); }

/// `[[job]]` text for an inverse-dynamics job on a window of the gait trial.
inline std::string idJob(const std::string& name, double t0, double t1,
                         const std::string& extra = "") {
  return "[[job]]\nname = \"" + name + "\"\ncommand = \"id\"\nmodel = \"" + gaitModel() +
         "\"\nkinematics = \"" + gaitKinematics() + "\"\nexternal-loads = \"" + gaitLoads() +
         "\"\nt0 = " + std::to_string(t0) + "\nt1 = " + std::to_string(t1) + "\n" + extra + "\n";
}

inline std::map<std::string, batch::JobRecord> summaryByJob(const std::string& path) {
  std::map<std::string, batch::JobRecord> byName;
  for (batch::JobRecord& r : batch::readSummaryCsv(path)) byName[r.name] = r;
  return byName;
}

inline std::vector<std::string> summaryOrder(const std::string& path) {
  std::vector<std::string> names;
  for (const batch::JobRecord& r : batch::readSummaryCsv(path)) names.push_back(r.name);
  return names;
}

/// A solution file's text without its `solver_duration=` line (a wall time: the one line a
/// rerun changes).
inline std::string withoutSolverDuration(const std::string& text) {
  return std::regex_replace(text, std::regex("\nsolver_duration=[^\n]*"), "");
}

/// `musco args…` started in the background, stdout and stderr to /dev/null.
inline pid_t spawnMusco(const std::vector<std::string>& args) {
  std::vector<std::string> all{MUSCO_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, MUSCO_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

/// Polls `condition` every 10 ms for up to `seconds`.
template <typename F>
bool waitFor(F condition, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

}  // namespace musco::test

// Results are the same bit for bit from run to run (README): each command run twice in two
// processes, every file it writes compared byte for byte, except the header line
// `solver_duration=` (a wall time). inverse_determinism_test.cpp checks the same within one
// process; here the processes differ (address layout, thread start-up, MUMPS's and the worker
// pool's scheduling).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "run_musco.hpp"

namespace musco {
namespace {

using test::runMusco;
using test::TempDir;

std::string withoutWallTime(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("solver_duration=", 0) != 0) out += line + "\n";
  return out;
}

// Every file musco wrote into dir, by name.
std::map<std::string, std::string> filesOf(const TempDir& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
    files[entry.path().filename().string()] = withoutWallTime(test::slurp(entry.path().string()));
  return files;
}

// Runs `arguments(dir)` in two fresh folders and compares what was written.
template <class Arguments>
void expectIdenticalRuns(const Arguments& arguments, size_t expectedFiles) {
  TempDir first, second;
  for (const TempDir* dir : {&first, &second}) {
    const test::MuscoRun run = runMusco(arguments(*dir));
    ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  }
  const auto a = filesOf(first), b = filesOf(second);
  ASSERT_EQ(a.size(), expectedFiles);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_GT(text.size(), 100u) << name;
    EXPECT_TRUE(text == b.at(name)) << name << " differs between the two runs";
  }
}

TEST(DeterminismAcrossProcesses, InverseWritesTheSameFilesTwice) {
  expectIdenticalRuns(
      [](const TempDir& dir) {
        return "inverse " + test::sourcePath("examples/rajagopal18_inverse.toml") + " --output " +
               dir.file("solution.sto") + " --outputs " + dir.file("outputs.sto") + " --quiet";
      },
      2);
}

TEST(DeterminismAcrossProcesses, StaticOptimizationWritesTheSameFilesTwice) {
  const std::string d = test::sourcePath("data/gait10dof18musc/reference/static_optimization/");
  expectIdenticalRuns(
      [&](const TempDir& dir) {
        return "static-optimization --model " + d + "subject01_adjusted_spring.osim --actuators " +
               d + "gait10dof_Actuators_weak.xml --kinematics " + d +
               "walk_subject01_Kinematics_q.sto --external-loads " + d +
               "externalForces.xml --t0 0.5 --t1 1.3 --threads 2 --output-prefix " +
               dir.file("walk") + " --quiet";
      },
      2);  // walk_activation.sto, walk_force.sto
}

TEST(DeterminismAcrossProcesses, SolveWritesTheSameFilesTwice) {
  expectIdenticalRuns(
      [](const TempDir& dir) {
        return "solve " + test::sourcePath("examples/pendulum_swing_up_solve.toml") + " --output " +
               dir.file("solution.sto") + " --quiet";
      },
      1);
}

}  // namespace
}  // namespace musco

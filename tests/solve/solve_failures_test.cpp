// Numerical failure modes of `musco solve` (issue 16 item 4), each on a problem built to
// trigger it: the wall-clock limit ([solver] max-time), a problem whose bounds contradict its
// fixed endpoint (infeasible), and a NaN from the model's functions at a degenerate state. Each
// exits 1 with a message naming the cause and what to try, and writes the last iterate with
// success=false; none crashes or hangs. (The iteration limit: solve_command_test.cpp,
// AFailedSolveWritesItsLastIterateAndExitsOne; inverse_command_test.cpp for `musco inverse`.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "../cli/time_limit_check.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::swingUpProblem;
using test::TempDir;

std::string field(const std::string& text, const std::string& key) {
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  const auto end = text.find('\n', at);
  return text.substr(at, end - at);
}

// A limit already passed at the first intermediate callback: stopped at iteration 0.
TEST(SolveFailures, TimeLimitWritesTheLastIterateAndExitsOne) {
  TempDir dir;
  const std::string sol = dir.file("sol.sto");
  const MuscoRun run =
      runMusco("solve " + dir.write("p.toml", swingUpProblem() + "max-time = 1e-9\n") +
               " --output " + sol + " --quiet");
  test::expectStoppedAtTheTimeLimit(run, sol, "[solver] max-time");
}

// A solve that would run for minutes (a tolerance limited-memory Ipopt never reaches, an
// iteration limit it would take minutes to use) stops at the limit, after some iterations.
// On the 30-interval swing-up Ipopt's acceptable-level stop came after 118 iterations, under a
// second since SimbodyModel::setState keeps the Simbody stages that still hold; 300 intervals
// make each iteration ~10× dearer and the stop far later than the limit.
TEST(SolveFailures, TimeLimitStopsALongSolve) {
  TempDir dir;
  std::string problem = swingUpProblem();
  problem.replace(problem.find("tolerance = 1e-6"), 16, "tolerance = 1e-300");
  problem.replace(problem.find("hessian = \"exact\""), 17, "hessian = \"limited-memory\"");
  problem.replace(problem.find("num-intervals = 30"), 18, "num-intervals = 300");
  problem += "max-iterations = 1000000\nmax-time = 1\n";
  const auto start = std::chrono::steady_clock::now();
  const MuscoRun run =
      runMusco("solve " + dir.write("p.toml", problem) + " --output " + dir.file("sol.sto"));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("ipopt: Maximum_WallTime_Exceeded (FAILED)"), std::string::npos)
      << run.out;
  std::printf("%s\n%s\nwhole run %.2f s\n", field(run.out, "ipopt:").c_str(),
              field(run.out, "time: solve").c_str(), seconds);
  EXPECT_EQ(run.out.find("ipopt: Maximum_WallTime_Exceeded (FAILED), 0 iterations"),
            std::string::npos);
  // One iteration is ~6 ms; the rest is loading the model (~0.1 s). Generous for a loaded
  // machine, and far below the minutes the solve would take.
  EXPECT_LT(seconds, 10.0);
}

TEST(SolveFailures, BadTimeLimitIsAnInputError) {
  TempDir dir;
  for (const std::string bad : {"0", "-1", "1e300", "nan", "\"1\""}) {
    const std::string file = dir.write("p.toml", swingUpProblem() + "max-time = " + bad + "\n");
    const MuscoRun run = runMusco("solve " + file + " --output " + dir.file("sol.sto"));
    EXPECT_EQ(run.exitCode, 2) << bad << run.err;
    EXPECT_NE(run.err.find(file + ":"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("key 'solver.max-time': expected"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("sol.sto")));
  }
}

// A fixed endpoint outside the variable's own bounds is a contradiction in the file: an input
// error naming the file, line and key (exit 2, nothing written), not a solve.
TEST(SolveFailures, EndpointOutsideItsBoundsIsAnInputError) {
  TempDir dir;
  std::string problem = swingUpProblem();
  problem.replace(problem.find("bounds = [-10, 10]"), 18, "bounds = [-1, 1]");
  const std::string file = dir.write("p.toml", problem);
  const MuscoRun run = runMusco("solve " + file + " --output " + dir.file("sol.sto"));
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find(file + ":"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("key 'bounds.\"/jointset/pin/theta/value\".final': [3.141592653589793, "
                         "3.141592653589793] lies outside the variable's bounds [-1, 1]"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("sol.sto")));
}

// Bounds that cannot all hold: a torque of at most 0.1 N·m cannot lift the 1 kg pendulum (m g l
// = 4.9 N·m) to upright in 2 s. Ipopt gives up; the message says what to check.
TEST(SolveFailures, InfeasibleProblemExitsOneAndSaysWhatToCheck) {
  TempDir dir;
  std::string problem = swingUpProblem();
  problem.replace(problem.find("\"/forceset/tau\" = { bounds = [-1, 1] }"), 38,
                  "\"/forceset/tau\" = { bounds = [-0.01, 0.01] }");
  const std::string sol = dir.file("sol.sto");
  const MuscoRun run =
      runMusco("solve " + dir.write("p.toml", problem) + " --output " + sol + " --quiet");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  std::printf("%s\n", field(run.err, "error:").c_str());
  EXPECT_NE(run.err.find("error: the solve did not succeed (Infeasible_Problem_Detected)"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("check that the bounds, fixed values and constraints do not contradict "
                         "each other"),
            std::string::npos)
      << run.err;
  // ... and which constraints the last iterate violates, by group and time span.
  EXPECT_NE(run.err.find("\nother constraints the last iterate violates most:\n  "),
            std::string::npos)
      << run.err;
  EXPECT_EQ(readTable(sol).metadataValue("success").value_or(""), "false");
}

// A degenerate state: the hanging mass's muscle runs from the origin to the mass, so at height
// 0 its path has no length and no direction. Starting there, the model's functions give NaN;
// the solve must end with exit 1 and a message, not a crash, a hang or exit 3.
TEST(SolveFailures, NaNFromADegenerateStateExitsOne) {
  TempDir dir;
  const std::string problem =
      "[model]\nfile = \"" + test::sourcePath("models/hanging_mass/hanging_mass.osim") +
      "\"\ntendon = \"rigid\"\n[transcription]\nnum-intervals = 10\n[time]\ninitial = 0\n"
      "final = 0.5\n[bounds]\n"
      "\"/jointset/joint/height/value\" = { bounds = [0, 0.16], initial = 0, final = 0.14 }\n"
      "\"/jointset/joint/height/speed\" = { bounds = [-1, 1], initial = 0, final = 0 }\n"
      "\"/forceset/muscle\" = [0.01, 1]\n\"/forceset/muscle/activation\" = [0.01, 1]\n"
      "[goals.effort]\ntype = \"control-effort\"\n";
  const std::string sol = dir.file("sol.sto");
  const MuscoRun run =
      runMusco("solve " + dir.write("p.toml", problem) + " --output " + sol + " --quiet");
  std::printf("%s\n%s\n", field(run.out, "ipopt:").c_str(), field(run.err, "error:").c_str());
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("error: the solve did not succeed (Invalid_Number_Detected)"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("\na problem function returned NaN or Inf"), std::string::npos) << run.err;
  EXPECT_EQ(readTable(sol).metadataValue("success").value_or(""), "false");
}

}  // namespace
}  // namespace musco

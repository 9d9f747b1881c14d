// `musco verify --problem PROBLEM.toml --solution SOL.sto` (issue 12 item 6): a `musco solve`
// solution integrated forward from its own initial state with its own controls stays on its
// trajectory when converged, and leaves it when its controls are changed. The bundled solve
// examples are solved here, then verified; the figures each run measured are printed (they are
// the ones the README quotes and the default --drift-tolerance was chosen from).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "forward_json.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "run_musco.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::sourcePath;
using test::TempDir;
using test::worstAbs;

/// The tolerance the converged examples must meet: the default --drift-tolerance
/// (cli/solve_verification.hpp says how it was chosen from the figures printed here).
constexpr double kConvergedDrift = 0.02;

struct Verified {
  MuscoRun run;
  nlohmann::json report;
};

Verified verify(const std::string& problem, const std::string& solution, const TempDir& dir,
                const std::string& extra = "") {
  const std::string json = dir.file("verify.json");
  std::filesystem::remove(json);
  Verified v;
  v.run = runMusco("verify --problem " + problem + " --solution " + solution + " --output " + json +
                   " --quiet" + extra);
  if (std::filesystem::exists(json)) v.report = nlohmann::json::parse(test::slurp(json));
  return v;
}

std::string solve(const std::string& problem, const TempDir& dir) {
  const std::string solution = dir.file("solution.sto");
  const MuscoRun run = runMusco("solve " + problem + " --output " + solution + " --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  return solution;
}

/// The solution with every control (/forceset/<name>: actuator controls and muscle
/// excitations, not the muscles' states) multiplied by `factor`, written as `name`.
std::string withControlsScaled(const std::string& solution, double factor, const TempDir& dir,
                               const std::string& name) {
  Table t = readTable(solution);
  for (Eigen::Index c = 0; c < t.numColumns(); ++c)
    if (t.labels[c].rfind("/forceset/", 0) == 0 &&
        t.labels[c].find('/', std::string("/forceset/").size()) == std::string::npos)
      t.data.col(c) *= factor;
  writeTable(dir.file(name), t);
  return dir.file(name);
}

class VerifySolveExample : public ::testing::TestWithParam<const char*> {};

TEST_P(VerifySolveExample, ConvergedSolutionStaysOnItsTrajectoryChangedControlsDoNot) {
  TempDir dir;
  const std::string problem = sourcePath(std::string("examples/") + GetParam());
  const std::string solution = solve(problem, dir);

  const Verified ok = verify(problem, solution, dir);
  EXPECT_EQ(ok.run.exitCode, 0) << ok.run.out << ok.run.err;
  std::cout << ok.run.out;
  ASSERT_TRUE(ok.report.is_object()) << ok.run.err;
  const nlohmann::json& f = ok.report.at("forward");
  EXPECT_TRUE(ok.report.at("pass").get<bool>());
  EXPECT_TRUE(f.at("succeeded").get<bool>());
  EXPECT_TRUE(f.at("balance_residual_max").is_null());  // no accelerations to check against
  EXPECT_EQ(ok.report.at("drift_tolerance").get<double>(), kConvergedDrift);
  // Every state of the solution is compared: values and speeds.
  int values = 0, speeds = 0;
  for (const auto& [name, v] : f.at("drift_max").items()) {
    values += name.size() > 6 && name.compare(name.size() - 6, 6, "/value") == 0;
    speeds += name.size() > 6 && name.compare(name.size() - 6, 6, "/speed") == 0;
  }
  EXPECT_GT(values, 0);
  EXPECT_EQ(values, speeds);
  const double converged = worstAbs(f, "drift_max");
  std::cout << GetParam() << ": converged solution, worst |drift| of any state " << converged
            << " (rad or rad/s), at the end " << worstAbs(f, "drift_end") << "\n";
  EXPECT_LT(converged, kConvergedDrift);

  // Controls 1 % larger: the model leaves the solution's trajectory.
  const std::string changed = withControlsScaled(solution, 1.01, dir, "changed.sto");
  const Verified bad = verify(problem, changed, dir);
  EXPECT_EQ(bad.run.exitCode, 1) << bad.run.out << bad.run.err;
  ASSERT_TRUE(bad.report.is_object()) << bad.run.err;
  EXPECT_FALSE(bad.report.at("pass").get<bool>());
  EXPECT_NE(bad.run.err.find("drifts from the solution by"), std::string::npos) << bad.run.err;
  const double drifted = worstAbs(bad.report.at("forward"), "drift_max");
  std::cout << GetParam() << ": controls × 1.01, worst |drift| " << drifted << "\n";
  EXPECT_GT(drifted, 2.5 * kConvergedDrift);
}

INSTANTIATE_TEST_SUITE_P(BundledExamples, VerifySolveExample,
                         ::testing::Values("pendulum_swing_up_solve.toml",
                                           "double_pendulum_reach_solve.toml"));

// One muscle (compliant tendon, activation dynamics) lifting a mass in minimum time: the
// muscle states start from the solution's first row and are compared too. The motion is short
// (0.066 s) and small (1 cm): halving the excitation moves the states by 20× more than the
// converged drift, but still within the default tolerance (an absolute one: README).
TEST(VerifySolveCommand, HangingMassMuscleStatesAreIntegratedAndCompared) {
  TempDir dir;
  const std::string problem = sourcePath("examples/hanging_mass_solve.toml");
  const std::string solution = solve(problem, dir);
  const Verified ok = verify(problem, solution, dir);
  EXPECT_EQ(ok.run.exitCode, 0) << ok.run.out << ok.run.err;
  ASSERT_TRUE(ok.report.is_object()) << ok.run.err;
  const nlohmann::json& f = ok.report.at("forward").at("drift_max");
  for (const char* state :
       {"/jointset/joint/height/value", "/jointset/joint/height/speed",
        "/forceset/muscle/activation", "/forceset/muscle/normalized_tendon_force"})
    EXPECT_TRUE(f.contains(state)) << state << " in " << f.dump();
  const double converged = worstAbs(ok.report.at("forward"), "drift_max");
  std::cout << "hanging mass, converged: worst |drift| " << converged << " (" << f.dump() << ")\n";
  EXPECT_LT(converged, 2e-3);

  const std::string halved = withControlsScaled(solution, 0.5, dir, "halved.sto");
  const Verified bad = verify(problem, halved, dir);
  ASSERT_TRUE(bad.report.is_object()) << bad.run.err;
  const double drifted = worstAbs(bad.report.at("forward"), "drift_max");
  std::cout << "hanging mass, excitation × 0.5: worst |drift| " << drifted << " ("
            << bad.report.at("forward").at("drift_max").dump() << ")\n";
  EXPECT_GT(drifted, 10 * converged);
}

TEST(VerifySolveCommand, SolutionOfAnotherProblemIsAnInputErrorAndWritesNothing) {
  TempDir dir;
  const std::string pendulum = sourcePath("examples/pendulum_swing_up_solve.toml");
  const std::string solution = solve(pendulum, dir);
  const Verified v = verify(sourcePath("examples/double_pendulum_reach_solve.toml"), solution, dir);
  EXPECT_EQ(v.run.exitCode, 2) << v.run.out << v.run.err;
  EXPECT_NE(v.run.err.find("column '/jointset/pin/theta/value'"), std::string::npos) << v.run.err;
  EXPECT_NE(v.run.err.find(solution), std::string::npos) << v.run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("verify.json")));

  // A solution of another mesh: the row count names the problem's grid.
  Table t = readTable(solution);
  t.time.resize(t.time.size() - 2);
  t.data.conservativeResize(t.data.rows() - 2, Eigen::NoChange);
  writeTable(dir.file("short.sto"), t);
  const Verified shortRun = verify(pendulum, dir.file("short.sto"), dir);
  EXPECT_EQ(shortRun.run.exitCode, 2) << shortRun.run.err;
  EXPECT_NE(shortRun.run.err.find("grid points"), std::string::npos) << shortRun.run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("verify.json")));

  // --problem excludes the inverse problem's options; the tolerance must be positive.
  const Verified both = verify(pendulum, solution, dir, " --model x.osim");
  EXPECT_EQ(both.run.exitCode, 2) << both.run.err;
  const Verified zero = verify(pendulum, solution, dir, " --drift-tolerance 0");
  EXPECT_EQ(zero.run.exitCode, 2) << zero.run.err;
  EXPECT_NE(zero.run.err.find("--drift-tolerance"), std::string::npos) << zero.run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("verify.json")));
}

TEST(VerifySolveCommand, PlotsAndTrackingGains) {
  TempDir dir;
  const std::string pendulum = sourcePath("examples/pendulum_swing_up_solve.toml");
  const std::string solution = solve(pendulum, dir);
  const Verified v = verify(pendulum, withControlsScaled(solution, 1.01, dir, "changed.sto"), dir,
                            " --track-gains 100,10 --plots " + dir.file("plots"));
  ASSERT_TRUE(v.report.is_object()) << v.run.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("plots/drift.svg")));
  const nlohmann::json& f = v.report.at("forward");
  EXPECT_EQ(f.at("track_gains").at("kp").get<double>(), 100);
  std::cout << "pendulum, controls × 1.01 with PD (100, 10): worst |drift| "
            << worstAbs(f, "drift_max") << ", PD force max " << worstAbs(f, "tracking_force_max")
            << " N·m\n";
  EXPECT_GT(worstAbs(f, "tracking_force_max"), 0);
}

}  // namespace
}  // namespace musco

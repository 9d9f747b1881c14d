// `musco verify --problem PROBLEM.toml --solution SOL.sto` (issue 12 item 6): a `musco solve`
// solution integrated forward from its own initial state with its own controls stays on its
// trajectory when converged, and leaves it when its controls are changed. The bundled solve
// examples are solved here, then verified; the figures each run measured are printed (they are
// the ones the README quotes and the default --drift-tolerance was chosen from).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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
using test::worstAbsOf;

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

/// The README's figures for one example: the worst drift of any value (rad) and of any speed
/// (rad/s), converged and with every control 1 % larger.
struct DriftFigures {
  const char* name;
  const char* problem;
  double value, speed, changedValue, changedSpeed;
};

/// Measured 2026-12-21 (README, `musco verify` of solve solutions); pinned within 5 %.
const DriftFigures kDriftFigures[] = {
    {"PendulumSwingUp", "pendulum_swing_up_solve.toml", 2.2e-4, 9.4e-4, 0.39, 1.7},
    {"DoublePendulumReach", "double_pendulum_reach_solve.toml", 8.4e-4, 9.7e-3, 0.031, 0.10},
};

void expectFigure(double measured, double figure, const char* what) {
  EXPECT_NEAR(measured, figure, 0.05 * figure) << what << ": README says " << figure;
}

class VerifySolveExample : public ::testing::TestWithParam<DriftFigures> {};

TEST_P(VerifySolveExample, ConvergedSolutionStaysOnItsTrajectoryChangedControlsDoNot) {
  TempDir dir;
  const DriftFigures& figures = GetParam();
  const std::string problem = sourcePath(std::string("examples/") + figures.problem);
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
  std::cout << figures.problem << ": converged solution, worst |drift| of any state " << converged
            << " (rad or rad/s), at the end " << worstAbs(f, "drift_end") << "; values "
            << worstAbsOf(f, "drift_max", "/value") << " rad, speeds "
            << worstAbsOf(f, "drift_max", "/speed") << " rad/s\n";
  EXPECT_LT(converged, kConvergedDrift);
  expectFigure(worstAbsOf(f, "drift_max", "/value"), figures.value, "converged, values");
  expectFigure(worstAbsOf(f, "drift_max", "/speed"), figures.speed, "converged, speeds");

  // Controls 1 % larger: the model leaves the solution's trajectory.
  const std::string changed = withControlsScaled(solution, 1.01, dir, "changed.sto");
  const Verified bad = verify(problem, changed, dir);
  EXPECT_EQ(bad.run.exitCode, 1) << bad.run.out << bad.run.err;
  ASSERT_TRUE(bad.report.is_object()) << bad.run.err;
  EXPECT_FALSE(bad.report.at("pass").get<bool>());
  EXPECT_NE(bad.run.err.find("drifts from the solution by"), std::string::npos) << bad.run.err;
  const nlohmann::json& g = bad.report.at("forward");
  const double drifted = worstAbs(g, "drift_max");
  std::cout << figures.problem << ": controls × 1.01, worst |drift| " << drifted << "; values "
            << worstAbsOf(g, "drift_max", "/value") << " rad, speeds "
            << worstAbsOf(g, "drift_max", "/speed") << " rad/s\n";
  EXPECT_GT(drifted, 2.5 * kConvergedDrift);
  expectFigure(worstAbsOf(g, "drift_max", "/value"), figures.changedValue, "× 1.01, values");
  expectFigure(worstAbsOf(g, "drift_max", "/speed"), figures.changedSpeed, "× 1.01, speeds");
}

INSTANTIATE_TEST_SUITE_P(BundledExamples, VerifySolveExample, ::testing::ValuesIn(kDriftFigures),
                         [](const ::testing::TestParamInfo<DriftFigures>& info) {
                           return std::string(info.param.name);
                         });

// README: "a converged solution drifts by its transcription error …, fourth order for
// Hermite–Simpson". Each example solved and verified on 20, 40 and 80 intervals; the ratios of
// the worst value drift and of the worst speed drift per halving, pinned within 5 % (each is a
// ratio of two measured drifts). Measured 2026-12-21: pendulum ×1/14.4 (values and speeds) from
// 20 to 40, then ×1/5.7 (the drift nears the integration's own error); double pendulum values
// ×1/13.9 then ×1/16.5, speeds ×1/6.6 then ×1/13.5. (The README said "every value ×1/16".)
TEST(VerifySolveCommand, DriftFallsWithTheFourthPowerOfTheMeshInterval) {
  struct Drifts {
    double value, speed;
  };
  const auto driftsOn = [](const std::string& example, int intervals) {
    TempDir dir;
    std::string text = test::slurp(sourcePath("examples/" + example));
    const std::string key = "num-intervals = ";
    const size_t at = text.find(key) + key.size();
    text.replace(at, text.find('\n', at) - at, std::to_string(intervals));
    const std::string from = "file = \"../";
    text.replace(text.find(from), from.size(), "file = \"" + sourcePath(""));
    const std::string problem = dir.write("problem.toml", text);
    const Verified v = verify(problem, solve(problem, dir), dir);
    EXPECT_EQ(v.run.exitCode, 0) << v.run.out << v.run.err;
    const nlohmann::json& f = v.report.at("forward");
    return Drifts{worstAbsOf(f, "drift_max", "/value"), worstAbsOf(f, "drift_max", "/speed")};
  };
  struct Expected {
    const char* example;
    double value20to40, speed20to40, value40to80, speed40to80;  // ratios
  };
  for (const Expected& e : {Expected{"pendulum_swing_up_solve.toml", 14.4, 14.4, 5.67, 5.63},
                            Expected{"double_pendulum_reach_solve.toml", 13.9, 6.6, 16.5, 13.5}}) {
    const Drifts d20 = driftsOn(e.example, 20), d40 = driftsOn(e.example, 40),
                 d80 = driftsOn(e.example, 80);
    std::printf(
        "%s: worst value drift %.3g, %.3g, %.3g rad (×1/%.3g, ×1/%.3g), speed drift %.3g, %.3g, "
        "%.3g rad/s (×1/%.3g, ×1/%.3g) on 20, 40, 80 intervals\n",
        e.example, d20.value, d40.value, d80.value, d20.value / d40.value, d40.value / d80.value,
        d20.speed, d40.speed, d80.speed, d20.speed / d40.speed, d40.speed / d80.speed);
    const auto ratio = [&](double measured, double stated, const char* what) {
      EXPECT_NEAR(measured, stated, 0.05 * stated) << e.example << ": " << what;
    };
    ratio(d20.value / d40.value, e.value20to40, "values, 20 to 40");
    ratio(d20.speed / d40.speed, e.speed20to40, "speeds, 20 to 40");
    ratio(d40.value / d80.value, e.value40to80, "values, 40 to 80");
    ratio(d40.speed / d80.speed, e.speed40to80, "speeds, 40 to 80");
  }
}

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
  // README: 6.2e-4 converged (the normalized tendon force), 6.9e-8 m in height; within 5 %.
  expectFigure(f.at("/forceset/muscle/normalized_tendon_force").get<double>(), 6.2e-4,
               "converged, normalized tendon force");
  expectFigure(converged, 6.2e-4, "converged, worst state");
  expectFigure(std::abs(f.at("/jointset/joint/height/value").get<double>()), 6.9e-8,
               "converged, height");

  const std::string halved = withControlsScaled(solution, 0.5, dir, "halved.sto");
  const Verified bad = verify(problem, halved, dir);
  ASSERT_TRUE(bad.report.is_object()) << bad.run.err;
  const double drifted = worstAbs(bad.report.at("forward"), "drift_max");
  std::cout << "hanging mass, excitation × 0.5: worst |drift| " << drifted << " ("
            << bad.report.at("forward").at("drift_max").dump() << ")\n";
  EXPECT_GT(drifted, 10 * converged);
  // README: 1.5e-2 (the activation) with the excitation halved; within 5 %.
  expectFigure(
      std::abs(
          bad.report.at("forward").at("drift_max").at("/forceset/muscle/activation").get<double>()),
      1.5e-2, "excitation × 0.5, activation");
  expectFigure(drifted, 1.5e-2, "excitation × 0.5, worst state");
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

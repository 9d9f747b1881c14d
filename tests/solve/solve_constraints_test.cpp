// Kinematic constraints declared in the problem file ([constraints.<name>], docs/solve.md): the
// double pendulum's tip (the point mass of `lower`, 0.5 m down its link) held on the line
// y = −0.6 m while it slides from x = −0.3 to x = 0.3 m in 1 s with least effort (implicit
// mode), in both transcriptions, as tests/dynamics/kinematic_constraint_test.cpp builds it in
// the library (objectives 0.664044 trapezoidal, 0.660788 Hermite–Simpson at 20 intervals);
// and the multiplier penalty w_λ ∫‖λ‖² dt on it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/table_reader.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::headerNumber;
using test::MuscoRun;
using test::runMusco;
using test::solveProblem;
using test::TempDir;

constexpr double kL1 = 0.7, kL2 = 0.5, kLineY = -0.6;

/// Joint angles that put the tip at (x, y) with the elbow bent positively.
std::pair<double, double> inverseKinematics(double x, double y) {
  const double q1 = std::acos((x * x + y * y - kL1 * kL1 - kL2 * kL2) / (2 * kL1 * kL2));
  return {std::atan2(x, -y) - std::atan2(kL2 * std::sin(q1), kL1 + kL2 * std::cos(q1)), q1};
}

std::string slideProblem(const std::string& scheme, const std::string& extraGoals = "") {
  const auto [a0, a1] = inverseKinematics(-0.3, kLineY);
  const auto [b0, b1] = inverseKinematics(0.3, kLineY);
  char bounds[600];
  std::snprintf(bounds, sizeof bounds,
                "\"/jointset/shoulder/q0/value\" = { bounds = [-10, 10], initial = %.17g, "
                "final = %.17g }\n"
                "\"/jointset/elbow/q1/value\" = { bounds = [-10, 10], initial = %.17g, "
                "final = %.17g }\n"
                "\"/jointset/shoulder/q0/speed\" = { initial = 0, final = 0 }\n"
                "\"/jointset/elbow/q1/speed\" = { initial = 0, final = 0 }\n",
                a0, b0, a1, b1);
  return "[model]\nfile = \"" + test::sourcePath("models/pendulum/double_pendulum.osim") +
         "\"\n\n[dynamics]\nmode = \"implicit\"\n\n[transcription]\nscheme = \"" + scheme +
         "\"\nnum-intervals = 20\n\n[time]\nfinal = 1\n\n[bounds]\n" + bounds +
         "\n[constraints.tip]\ntype = \"point-on-line\"\nbody = \"lower\"\n"
         "station = [0, -0.5, 0]\npoint = [0, -0.6, 0]\nnormals = [0, 1, 0]\n\n"
         "[goals.effort]\ntype = \"control-effort\"\n" +
         extraGoals +
         "\n[solver]\ntolerance = 1e-9\nconstraint-tolerance = 1e-10\nhessian = \"exact\"\n";
}

/// max |tip y − line| over the rows `every` apart from the first.
double worstPhi(const Table& t, int every, int first = 0) {
  const Eigen::VectorXd q0 = t.column("/jointset/shoulder/q0/value");
  const Eigen::VectorXd q1 = t.column("/jointset/elbow/q1/value");
  double worst = 0;
  for (int k = first; k < t.numRows(); k += every)
    worst =
        std::max(worst, std::abs(-kL1 * std::cos(q0[k]) - kL2 * std::cos(q0[k] + q1[k]) - kLineY));
  return worst;
}

TEST(SolveConstraints, ATipHeldOnALineInBothTranscriptions) {
  TempDir dir;
  const Table trap = solveProblem(dir, "trap", slideProblem("trapezoidal"));
  const Table hs = solveProblem(dir, "hs", slideProblem("hermite-simpson"));
  ASSERT_GT(trap.numRows() * hs.numRows(), 0);
  EXPECT_EQ(hs.metadataValue("num_multipliers").value_or(""), "1");
  const double gamma = hs.column("/constraintset/tip/gamma_0").cwiseAbs().maxCoeff();
  const double lambda = hs.column("/constraintset/tip/lambda_0").cwiseAbs().maxCoeff();
  std::printf(
      "tip on a line from the problem file: trapezoidal objective %.6f (library 0.664044), "
      "|φ| %.1e; Hermite–Simpson %.6f (library 0.660788), |φ| %.1e at mesh points, %.1e at "
      "midpoints, max |γ̄| %.1e, max |λ| %.3f N\n",
      headerNumber(trap, "objective"), worstPhi(trap, 1), headerNumber(hs, "objective"),
      worstPhi(hs, 2), worstPhi(hs, 2, 1), gamma, lambda);
  EXPECT_NEAR(headerNumber(trap, "objective"), 0.664044, 1e-6);
  EXPECT_NEAR(headerNumber(hs, "objective"), 0.660788, 1e-6);
  EXPECT_LT(worstPhi(trap, 1), 1e-8);
  EXPECT_LT(worstPhi(hs, 2), 1e-8);
  EXPECT_LT(worstPhi(hs, 2, 1), 1e-8);
  EXPECT_GT(gamma, 1e-6);  // the velocity correction acts
  EXPECT_GT(lambda, 1.0);  // the constraint carries load
}

TEST(SolveConstraints, TheMultiplierPenaltyLowersTheConstraintForce) {
  TempDir dir;
  const Table plain = solveProblem(dir, "plain", slideProblem("hermite-simpson"));
  const Table penalised =
      solveProblem(dir, "penalised",
                   slideProblem("hermite-simpson",
                                "[goals.lambda]\ntype = \"multiplier-penalty\"\n"
                                "weight = 0.01\n"));
  ASSERT_GT(plain.numRows() * penalised.numRows(), 0);
  auto rms = [](const Eigen::VectorXd& v) { return std::sqrt(v.squaredNorm() / v.size()); };
  const double before = rms(plain.column("/constraintset/tip/lambda_0"));
  const double after = rms(penalised.column("/constraintset/tip/lambda_0"));
  std::printf(
      "multiplier penalty 0.01: λ RMS %.4f → %.4f N, effort %.6f → %.6f, objective_lambda %.6f, "
      "|φ| %.1e\n",
      before, after, headerNumber(plain, "objective_effort"),
      headerNumber(penalised, "objective_effort"), headerNumber(penalised, "objective_lambda"),
      worstPhi(penalised, 1));
  EXPECT_LT(after, before);
  EXPECT_GT(headerNumber(penalised, "objective_effort"), headerNumber(plain, "objective_effort"));
  EXPECT_LT(worstPhi(penalised, 1), 1e-8);
}

TEST(SolveConstraints, TheBundledExampleIsThisProblem) {
  TempDir dir;
  const MuscoRun run =
      runMusco("solve " + test::sourcePath("examples/double_pendulum_tip_on_line_solve.toml") +
               " --output " + dir.file("sol.sto") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const Table s = readTable(dir.file("sol.sto"));
  std::printf("tip-on-line example: objective %.10f, |φ| %.1e\n", headerNumber(s, "objective"),
              worstPhi(s, 1));
  EXPECT_NEAR(headerNumber(s, "objective"), 0.660788, 1e-6);
  EXPECT_LT(worstPhi(s, 1), 1.4e-11);  // README: 4.6e-12 m (×3)
}

}  // namespace
}  // namespace musco

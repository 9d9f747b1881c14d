// A body mass as a parameter of `musco solve` ([parameters], docs/solve.md): the pendulum swung
// by a constant torque of 3 N·m (the control fixed at 0.3) from rest for 1 s is solved with its
// bob's mass, 1 kg; then the bob's mass is free in [0.2, 5] kg from a guess of 2 kg and the
// swing's θ and ω are tracked. θ̈ = 3/(m l²) − (g/l) sin θ: the motion fixes m.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/table_reader.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::TempDir;

std::string swingProblem(const std::string& extra, const std::string& mode = "implicit") {
  return "[model]\nfile = \"" + test::pendulumModel() + "\"\n\n[dynamics]\nmode = \"" + mode +
         "\"\n\n[transcription]\nnum-intervals = 20\n\n"
         "[time]\nfinal = 1\n\n[bounds]\n"
         "\"/jointset/pin/theta/value\" = { initial = 0 }\n"
         "\"/jointset/pin/theta/speed\" = { initial = 0 }\n"
         "\"/forceset/tau\" = 0.3\n\n" +
         extra +
         "\n[solver]\ntolerance = 1e-10\nconstraint-tolerance = 1e-12\n"
         "hessian = \"exact\"\n";
}

/// Solves the swing with the model's mass, then estimates the mass from it (both in `mode`);
/// the estimate's solution table (in `dir`).
Table estimateFromTheSwing(const TempDir& dir, const std::string& mode) {
  const std::string swing = dir.file(mode + "_swing.sto");
  MuscoRun run =
      runMusco("solve " +
               dir.write(mode + "_swing.toml",
                         swingProblem("[goals.effort]\ntype = \"control-effort\"\n", mode)) +
               " --output " + swing + " --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  const std::string estimate = dir.file(mode + "_estimate.sto");
  run = runMusco(
      "solve " +
      dir.write(mode + "_estimate.toml",
                swingProblem("[goals.track]\ntype = \"state-tracking\"\nreference = \"" + swing +
                                 "\"\nallow-unused-columns = true\nweight = 100\n\n"
                                 "[parameters]\n\"/bodyset/bob/mass\" = { bounds = "
                                 "[0.2, 5], guess = 2 }\n",
                             mode)) +
      " --output " + estimate + " --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  if (run.exitCode != 0) return {};
  std::cout << run.out;
  EXPECT_NE(run.out.find("parameter /bodyset/bob/mass: "), std::string::npos);
  return readTable(estimate);
}

TEST(SolveParameters, ABodyMassIsEstimatedFromTheSwingItGenerated) {
  TempDir dir;
  const Table s = estimateFromTheSwing(dir, "implicit");
  const Table e = estimateFromTheSwing(dir, "explicit");
  ASSERT_GT(s.numRows() * e.numRows(), 0);
  EXPECT_EQ(s.metadataValue("num_parameters").value_or(""), "1");
  const Eigen::VectorXd mass = s.column("/bodyset/bob/mass");
  EXPECT_EQ(mass.maxCoeff(), mass.minCoeff());  // one value, every row
  const double relative = std::abs(mass[0] - 1.0);
  const double explicitRelative = std::abs(e.column("/bodyset/bob/mass")[0] - 1.0);
  std::printf(
      "estimated bob mass %.12f kg implicit, %.12f kg explicit (true 1, from a guess of 2): "
      "relative errors %.2e, %.2e\n",
      mass[0], e.column("/bodyset/bob/mass")[0], relative, explicitRelative);
  EXPECT_LT(relative, 1e-6);
  EXPECT_LT(explicitRelative, 4.5e-13);  // README: 1.5e-13 (×3)
  const std::string swing = dir.file("implicit_swing.sto");
  const std::string estimate = dir.file("implicit_estimate.sto");
  MuscoRun run;

  // The estimate as the initial guess of the same problem (no iteration: the guess is written
  // back): the parameter column is read, not the bounds' midpoint 2.6.
  run = runMusco(
      "solve " +
      dir.write("again.toml",
                swingProblem("[goals.track]\ntype = \"state-tracking\"\nreference = \"" + swing +
                             "\"\nallow-unused-columns = true\nweight = 100\n\n"
                             "[parameters]\n\"/bodyset/bob/mass\" = { bounds = [0.2, 5] }\n\n"
                             "[initial-guess]\nfile = \"" +
                             estimate + "\"\n") +
                    "max-iterations = 0\n") +
      " --output " + dir.file("again.sto") + " --quiet");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;  // no iteration: not converged
  const Table again = readTable(dir.file("again.sto"));
  EXPECT_NEAR(again.column("/bodyset/bob/mass")[0], mass[0], 1e-9);
}

}  // namespace
}  // namespace musco

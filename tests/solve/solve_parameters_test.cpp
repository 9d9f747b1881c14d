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

std::string swingProblem(const std::string& extra) {
  return "[model]\nfile = \"" + test::pendulumModel() +
         "\"\n\n[dynamics]\nmode = \"implicit\"\n\n[transcription]\nnum-intervals = 20\n\n"
         "[time]\nfinal = 1\n\n[bounds]\n"
         "\"/jointset/pin/theta/value\" = { initial = 0 }\n"
         "\"/jointset/pin/theta/speed\" = { initial = 0 }\n"
         "\"/forceset/tau\" = 0.3\n\n" +
         extra +
         "\n[solver]\ntolerance = 1e-10\nconstraint-tolerance = 1e-12\n"
         "hessian = \"exact\"\n";
}

TEST(SolveParameters, ABodyMassIsEstimatedFromTheSwingItGenerated) {
  TempDir dir;
  const std::string swing = dir.file("swing.sto");
  MuscoRun run = runMusco("solve " +
                          dir.write("swing.toml", swingProblem("[goals.effort]\ntype = "
                                                               "\"control-effort\"\n")) +
                          " --output " + swing + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;

  const std::string estimate = dir.file("estimate.sto");
  run = runMusco(
      "solve " +
      dir.write("estimate.toml",
                swingProblem("[goals.track]\ntype = \"state-tracking\"\nreference = \"" + swing +
                             "\"\nallow-unused-columns = true\nweight = 100\n\n"
                             "[parameters]\n\"/bodyset/bob/mass\" = { bounds = "
                             "[0.2, 5], guess = 2 }\n")) +
      " --output " + estimate + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("parameter /bodyset/bob/mass: "), std::string::npos);
  const Table s = readTable(estimate);
  EXPECT_EQ(s.metadataValue("num_parameters").value_or(""), "1");
  const Eigen::VectorXd mass = s.column("/bodyset/bob/mass");
  EXPECT_EQ(mass.maxCoeff(), mass.minCoeff());  // one value, every row
  const double relative = std::abs(mass[0] - 1.0);
  std::printf("estimated bob mass %.12f kg (true 1, from a guess of 2): relative error %.2e\n",
              mass[0], relative);
  EXPECT_LT(relative, 1e-6);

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

// `musco static-optimization` on OpenSim's reference setup (gait10dof18musc ankle spring): exit
// code, both tables with OpenSim's column names and one row per reference frame, the summary;
// bad options exit 2 and write nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io/table_reader.hpp"
#include "run_musco.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::TempDir;

std::string referenceArguments(const TempDir& dir) {
  const std::string d = test::sourcePath("data/gait10dof18musc/reference/static_optimization/");
  return "static-optimization --model " + d + "subject01_adjusted_spring.osim --actuators " + d +
         "gait10dof_Actuators_weak.xml --kinematics " + d +
         "walk_subject01_Kinematics_q.sto --external-loads " + d +
         "externalForces.xml --t0 0.5 --t1 1.3 --step-interval 10 --output-prefix " +
         dir.file("walk");
}

// Label line and number of data rows of a written table.
std::pair<std::string, int> labelsAndRows(const std::string& path) {
  std::istringstream in(test::slurp(path));
  std::string line, labels;
  bool header = true;
  int rows = 0;
  while (std::getline(in, line)) {
    if (header) {
      if (line == "endheader") header = false;
      continue;
    }
    if (labels.empty())
      labels = line;
    else if (!line.empty())
      ++rows;
  }
  return {labels, rows};
}

TEST(StaticOptimizationCommand, ReferenceSetupWritesOpenSimsTables) {
  TempDir dir;
  const MuscoRun run = runMusco(referenceArguments(dir));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("frames:    84 from 0.5 to 1.3 s"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("84 of 84 frames converged"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("worst |moment-balance residual|"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("the model already has actuators named FX"), std::string::npos);
  // The reference files' label lines (counted from them, not typed in).
  const std::string ref = test::sourcePath(
      "data/gait10dof18musc/reference/static_optimization/"
      "std_walk_subject01_ankle_spring_StaticOptimization_");
  const auto [activationLabels, activationRows] = labelsAndRows(dir.file("walk_activation.sto"));
  const auto [refLabels, refRows] = labelsAndRows(ref + "activation.sto");
  EXPECT_EQ(activationLabels, refLabels);
  EXPECT_EQ(activationRows, refRows);
  const auto [forceLabels, forceRows] = labelsAndRows(dir.file("walk_force.sto"));
  EXPECT_EQ(forceRows, refRows);
  for (const char* label : {"soleus_r", "AnkleLimitSpringDamper", "FX", "lumbar_extension_reserve"})
    EXPECT_NE(forceLabels.find(label), std::string::npos) << label;
}

TEST(StaticOptimizationCommand, OpenSimIpoptSolverRunsTheReferenceSetup) {
  TempDir dir;
  const MuscoRun run = runMusco(referenceArguments(dir) + " --solver opensim-ipopt");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("solver:    opensim-ipopt (tolerance 0.0001, at most 100 iterations): "),
            std::string::npos)
      << run.out;
  // Ipopt stops with an error on a frame or so (restoration failure) whose last iterate meets
  // the equations: recorded, as OpenSim does, named in a warning, and not a failure.
  if (run.out.find("84 of 84 frames converged") == std::string::npos) {
    EXPECT_NE(run.err.find("stopped without converging but its last iterate meets the equations "
                           "of motion (recorded, as OpenSim does): "),
              std::string::npos)
        << run.err;
  }
  EXPECT_EQ(labelsAndRows(dir.file("walk_activation.sto")).second, 84);
}

// --actuators are appended before --weld: welding knee_r drops the file's knee_angle_r_reserve,
// with a warning, instead of failing on a reserve whose coordinate is gone.
TEST(StaticOptimizationCommand, WeldDropsTheActuatorsFileReservesOfWeldedCoordinates) {
  TempDir dir;
  const MuscoRun run = runMusco(referenceArguments(dir) + " --weld knee_r --allow-extra-columns");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.err.find("knee_angle_r_reserve"), std::string::npos) << run.err;
  const std::string labels = labelsAndRows(dir.file("walk_activation.sto")).first;
  EXPECT_EQ(labels.find("knee_angle_r_reserve"), std::string::npos) << labels;
  EXPECT_NE(labels.find("knee_angle_l_reserve"), std::string::npos) << labels;
}

TEST(StaticOptimizationCommand, BadOptionsExitTwoAndWriteNothing) {
  TempDir dir;
  for (const std::string& bad : {std::string(" --exponent 1"), std::string(" --physiology maybe"),
                                 std::string(" --filter 0"), std::string(" --solver ipopt"),
                                 std::string(" --solver opensim-ipopt --max-iterations 0"),
                                 std::string(" --solver opensim-ipopt --convergence-tolerance 0"),
                                 std::string(" --max-time 0"), std::string(" --max-time -1")}) {
    const MuscoRun run = runMusco(referenceArguments(dir) + bad);
    EXPECT_EQ(run.exitCode, 2) << bad;
    EXPECT_NE(run.err.find("error: --"), std::string::npos) << run.err;
  }
  const auto entries = dir.entries();
  for (const std::string& e : entries) EXPECT_EQ(e.find("walk"), std::string::npos) << e;
}

// --max-time is checked before each frame: frames not started by then are NaN rows, exit 1.
TEST(StaticOptimizationCommand, TimeLimitLeavesTheRemainingFramesUnsolved) {
  TempDir dir;
  const MuscoRun run = runMusco(referenceArguments(dir) + " --max-time 1e-9");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("error: the wall-clock time limit of 1e-09 s (--max-time) was reached: "),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("frames were not solved (written as NaN rows)"), std::string::npos)
      << run.err;
  const Table activations = readTable(dir.file("walk_activation.sto"));
  ASSERT_GT(activations.numRows(), 0);
  EXPECT_TRUE(std::isnan(activations.data(activations.numRows() - 1, 0)));
  // A limit that is not reached changes nothing.
  TempDir generous;
  const MuscoRun full = runMusco(referenceArguments(generous) + " --max-time 1000");
  EXPECT_EQ(full.exitCode, 0) << full.out << full.err;
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// Welds from a setup file's array (`weld = ["knee_r", "knee_l"]`) as from repeated --weld:
// the array arrives as one comma-separated value, which --weld splits (it was read as one joint
// named "knee_r,knee_l").
TEST(StaticOptimizationCommand, WeldArrayInASetupFile) {
  TempDir dir;
  dir.write("setup.toml", "weld = [\"knee_r\", \"knee_l\"]\nallow-extra-columns = true\n");
  std::string arguments = referenceArguments(dir);
  arguments.insert(std::string("static-optimization").size(), " " + dir.file("setup.toml"));
  const MuscoRun run = runMusco(arguments);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::string labels = labelsAndRows(dir.file("walk_activation.sto")).first;
  EXPECT_EQ(labels.find("knee_angle_r_reserve"), std::string::npos) << labels;
  EXPECT_EQ(labels.find("knee_angle_l_reserve"), std::string::npos) << labels;
}

// A tendon longer than its path runs, with a warning naming the muscle, the frames and the
// first time (the model derived at test time from the reference model, soleus_r's
// tendon_slack_length set to 1.5 m); without it, no such warning.
TEST(StaticOptimizationCommand, TendonLongerThanItsPathIsWarned) {
  TempDir dir;
  const std::string d = test::sourcePath("data/gait10dof18musc/reference/static_optimization/");
  std::string model = test::slurp(d + "subject01_adjusted_spring.osim");
  const std::size_t muscle = model.find("name=\"soleus_r\"");
  ASSERT_NE(muscle, std::string::npos);
  const std::size_t open = model.find("<tendon_slack_length>", muscle);
  const std::size_t close = model.find("</tendon_slack_length>", open);
  ASSERT_NE(close, std::string::npos);
  model.replace(open, close - open, "<tendon_slack_length>1.5");
  dir.write("long_tendon.osim", model);
  const MuscoRun clean = runMusco(referenceArguments(dir));
  std::string arguments = referenceArguments(dir);
  arguments.replace(arguments.find(d + "subject01_adjusted_spring.osim"),
                    (d + "subject01_adjusted_spring.osim").size(), dir.file("long_tendon.osim"));
  const MuscoRun run = runMusco(arguments);
  EXPECT_NE(run.exitCode, 2) << run.err;
  EXPECT_NE(run.err.find("muscle 'soleus_r': tendon_slack_length 1.5 m is not shorter than its "
                         "path in 84 of 84 frames (first at 0.5 s"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(clean.err.find("is not shorter than its path"), std::string::npos) << clean.err;
}

}  // namespace
}  // namespace musco

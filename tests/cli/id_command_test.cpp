// `musco id`: run the built executable on the gait10dof18musc and rajagopal18 samples and on
// bad input; check exit codes (0 ok, 2 bad input, nothing written), messages and the output
// table's shape. The numbers themselves are checked against OpenSim in tests/model.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <sstream>

#include "run_musco.hpp"

namespace musco {
namespace {

using test::sourcePath;
using test::TempDir;

using IdRun = test::MuscoRun;
using test::runMusco;

std::string gaitArguments() {
  return "id --model " + sourcePath("data/gait10dof18musc/reference/subject01_pipeline.osim") +
         " --external-loads " + sourcePath("data/gait10dof18musc/subject01_walk_grf.xml") +
         " --filter 6";
}

const std::string kGaitIk = "data/gait10dof18musc/subject01_walk_IK.mot";

TEST(IdCommand, Gait10dofWritesOneColumnPerCoordinate) {
  TempDir dir;
  const std::string output = dir.file("id.sto");
  const IdRun run = runMusco(gaitArguments() + " --kinematics " + sourcePath(kGaitIk) +
                             " --t0 0 --t1 2.5 --output " + output);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("frames:    151 from -5.0000001e-07 to 2.4999985 s"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("output:    " + output), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("ankle_angle_r_moment"), std::string::npos) << run.out;

  std::istringstream lines(test::slurp(output));
  std::string line;
  while (std::getline(lines, line) && line != "endheader") {
  }
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(line.rfind("time\tpelvis_tilt_moment\tpelvis_tx_force\tpelvis_ty_force\t", 0), 0u)
      << line;
  int rows = 0, columns = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    ++rows;
    std::istringstream cells(line);
    std::string cell;
    columns = 0;
    while (cells >> cell) ++columns;
  }
  EXPECT_EQ(rows, 151);
  EXPECT_EQ(columns, 11);
}

TEST(IdCommand, MissingCoordinateIsBadInputAndWritesNothing) {
  TempDir dir;
  // The IK table without its last column (lumbar_extension).
  std::istringstream in(test::slurp(sourcePath(kGaitIk)));
  std::string text, line;
  bool data = false;
  while (std::getline(in, line)) {
    if (data) line = line.substr(0, line.find_last_of('\t'));
    if (line.rfind("time\t", 0) == 0) {
      data = true;
      line = line.substr(0, line.find_last_of('\t'));
    }
    text += line + "\n";
  }
  const std::string motion = dir.write("no_lumbar.mot", text);
  const std::string output = dir.file("id.sto");
  const IdRun run = runMusco(gaitArguments() + " --kinematics " + motion + " --output " + output);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("no_lumbar.mot"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("no column for coordinate 'lumbar_extension'"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST(IdCommand, WindowOutsideTheDataIsBadInput) {
  TempDir dir;
  const std::string output = dir.file("id.sto");
  const IdRun run = runMusco(gaitArguments() + " --kinematics " + sourcePath(kGaitIk) +
                             " --t0 -0.5 --output " + output);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("must lie inside the data [0.000000, 2.500000] s"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST(IdCommand, NonPositiveFilterIsBadInput) {
  TempDir dir;
  const std::string output = dir.file("id.sto");
  const IdRun run = runMusco(
      "id --model " + sourcePath("data/gait10dof18musc/reference/subject01_pipeline.osim") +
      " --filter 0 --kinematics " + sourcePath(kGaitIk) + " --output " + output);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("--filter 0: expected a cut-off frequency > 0 Hz"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST(IdCommand, ExtraColumnsNeedTheFlag) {
  TempDir dir;
  const std::string output = dir.file("id.sto");
  const std::string arguments =
      "id --model " + sourcePath("models/rajagopal18/subject_walk_armless_18musc.osim") +
      " --kinematics " + sourcePath("data/rajagopal18/subject_walk_armless_coordinates.mot") +
      " --external-loads " +
      sourcePath("data/rajagopal18/subject_walk_armless_external_loads.xml") +
      " --filter 6 --t0 0.3 --t1 1.2 --output " + output;
  const IdRun refused = runMusco(arguments);
  EXPECT_EQ(refused.exitCode, 2);
  EXPECT_NE(refused.err.find("14 columns match no coordinate"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("'arm_flex_r'"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--allow-extra-columns"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(output));

  const IdRun allowed = runMusco(arguments + " --allow-extra-columns");
  ASSERT_EQ(allowed.exitCode, 0) << allowed.err;
  EXPECT_NE(allowed.out.find("frames:    91 from 0.3 to 1.2 s"), std::string::npos) << allowed.out;
  EXPECT_NE(allowed.out.find("knee_angle_r_beta_force"), std::string::npos);
  EXPECT_NE(allowed.err.find("knee_angle_r_beta"), std::string::npos) << allowed.err;
  EXPECT_TRUE(std::filesystem::exists(output));
}

}  // namespace
}  // namespace musco

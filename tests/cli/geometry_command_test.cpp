// `musco geometry --moment-arms`: the moment-arm definition option. The default writes
// −∂lMT/∂q, `opensim` OpenSim's computeMomentArm (the unit-tension generalized force): the two
// tables agree on unwrapped paths and differ on wrapped ones (rajagopal18's med_gas_r, two
// wraps); a bad value is an input error (exit 2) that names the option and leaves no output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "io/table_reader.hpp"
#include "run_musco.hpp"

namespace musco {
namespace {

const std::string kModel = "models/rajagopal18/subject_walk_armless_18musc.osim";
const std::string kKinematics = "data/rajagopal18/subject_walk_armless_coordinates.mot";

std::string geometryArguments(const test::TempDir& dir, const std::string& arms,
                              const std::string& extra) {
  return "geometry --model " + test::sourcePath(kModel) + " --kinematics " +
         test::sourcePath(kKinematics) + " --output " + dir.file("lengths.sto") +
         " --moment-arms " + dir.file(arms) + " --allow-extra-columns --quiet" + extra;
}

TEST(GeometryCommand, MomentArmDefinitions) {
  const test::TempDir dir;
  const test::MuscoRun derivative = test::runMusco(geometryArguments(dir, "derivative.sto", ""));
  ASSERT_EQ(derivative.exitCode, 0) << derivative.err;
  EXPECT_NE(derivative.out.find("(moment arms, -dlMT/dq)"), std::string::npos) << derivative.out;
  const test::MuscoRun explicitDerivative =
      test::runMusco(geometryArguments(dir, "explicit.sto", " --moment-arm-definition derivative"));
  ASSERT_EQ(explicitDerivative.exitCode, 0) << explicitDerivative.err;
  const test::MuscoRun opensim =
      test::runMusco(geometryArguments(dir, "opensim.sto", " --moment-arm-definition opensim"));
  ASSERT_EQ(opensim.exitCode, 0) << opensim.err;
  EXPECT_NE(opensim.out.find("(moment arms, OpenSim computeMomentArm)"), std::string::npos)
      << opensim.out;

  const Table d = readTable(dir.file("derivative.sto"));
  const Table e = readTable(dir.file("explicit.sto"));
  const Table o = readTable(dir.file("opensim.sto"));
  ASSERT_EQ(d.labels, o.labels);
  ASSERT_EQ(d.numRows(), o.numRows());
  EXPECT_EQ((d.data - e.data).cwiseAbs().maxCoeff(), 0.0);
  // Unwrapped (soleus_r: no wrap) and wrapped (med_gas_r: two wraps) knee/ankle columns.
  auto maxDifference = [&](const std::string& label) {
    const Eigen::Index c = d.columnIndex(label);
    return (d.data.col(c) - o.data.col(c)).cwiseAbs().maxCoeff();
  };
  const double unwrapped = maxDifference("/forceset/soleus_r|moment_arm_ankle_angle_r");
  const double wrapped = maxDifference("/forceset/med_gas_r|moment_arm_knee_angle_r");
  std::printf(
      "geometry --moment-arm-definition: derivative - opensim, soleus_r ankle %.3e m, "
      "med_gas_r knee %.3e m\n",
      unwrapped, wrapped);
  EXPECT_LT(unwrapped, 1e-9);
  EXPECT_GT(wrapped, 1e-3);
}

TEST(GeometryCommand, BadMomentArmDefinitionIsAnInputError) {
  const test::TempDir dir;
  const test::MuscoRun run =
      test::runMusco(geometryArguments(dir, "arms.sto", " --moment-arm-definition geodesic"));
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("--moment-arm-definition geodesic: expected derivative or opensim"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("arms.sto")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("lengths.sto")));
}

}  // namespace
}  // namespace musco

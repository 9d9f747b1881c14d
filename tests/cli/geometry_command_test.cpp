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

namespace musco {
namespace {

// `--function-based-paths` with Moco's polynomial paths of example3DWalking: every muscle's
// lengths and moment arms come from its polynomial (within the fit of the GeometryPaths:
// tests/model/function_based_path_test.cpp); a set naming a muscle the model lacks is an input
// error naming the file and line, and nothing is written.
std::string fbpArguments(const test::TempDir& dir, const std::string& paths) {
  return "geometry --model " + test::sourcePath("models/rajagopal80_fbp/subject_walk_scaled.osim") +
         " --kinematics " + test::sourcePath("data/rajagopal80_fbp/coordinates.sto") +
         " --function-based-paths " + paths + " --weld mtp_r,mtp_l --allow-extra-columns" +
         " --output " + dir.file("lengths.sto") + " --moment-arms " + dir.file("arms.sto") +
         " --quiet";
}

TEST(GeometryCommand, FunctionBasedPaths) {
  const test::TempDir dir;
  const std::string paths =
      test::sourcePath("data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml");
  const test::MuscoRun run = test::runMusco(fbpArguments(dir, paths));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const Table lengths = readTable(dir.file("lengths.sto"));
  const Table arms = readTable(dir.file("arms.sto"));
  EXPECT_EQ(lengths.labels.size(), 80u);
  EXPECT_EQ(lengths.numRows(), 1350);
  // soleus_r's polynomial is of ankle_angle_r alone: no hip moment arm at all.
  EXPECT_EQ(arms.column("/forceset/soleus_r|moment_arm_hip_flexion_r").cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(arms.column("/forceset/soleus_r|moment_arm_ankle_angle_r").cwiseAbs().maxCoeff(), 0.03);
}

TEST(GeometryCommand, FunctionBasedPathForAnUnknownMuscle) {
  const test::TempDir dir;
  const std::string paths = dir.file("paths.xml");
  std::FILE* f = std::fopen(paths.c_str(), "w");
  std::fputs(
      "<OpenSimDocument Version=\"40600\"><Set_FunctionBasedPath_><objects>\n"
      "<FunctionBasedPath name=\"/forceset/nope_r\"><coordinate_paths>knee_angle_r"
      "</coordinate_paths><length_function><MultivariatePolynomialFunction><coefficients>0.3 0.1"
      "</coefficients><dimension>1</dimension><order>1</order></MultivariatePolynomialFunction>"
      "</length_function></FunctionBasedPath>\n</objects></Set_FunctionBasedPath_>"
      "</OpenSimDocument>\n",
      f);
  std::fclose(f);
  const test::MuscoRun run = test::runMusco(fbpArguments(dir, paths));
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find(paths + ":2: <FunctionBasedPath name='/forceset/nope_r'>: names force "
                                 "'/forceset/nope_r', but model"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("lengths.sto")));
}

}  // namespace
}  // namespace musco

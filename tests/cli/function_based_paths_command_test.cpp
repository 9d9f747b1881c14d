// `--function-based-paths` on the commands that build a model's muscles: the Moco example setup
// (examples/rajagopal80_fbp_inverse.toml) solves and verifies with Moco's polynomial paths,
// and static optimization runs on them; the same setup with the option emptied solves with the
// GeometryPaths. (Their solutions' difference is pinned in tests/inverse.)
#include <gtest/gtest.h>

#include <iostream>

#include "run_musco.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::sourcePath;
using test::TempDir;

std::string ipoptLine(const std::string& out) {
  const std::size_t at = out.find("ipopt:");
  return at == std::string::npos ? "" : out.substr(at, out.find('\n', at) - at);
}

TEST(FunctionBasedPathsCommand, MocoExampleSolvesAndVerifies) {
  const TempDir dir;
  const MuscoRun run =
      runMusco("inverse " + sourcePath("examples/rajagopal80_fbp_inverse.toml") + " --output " +
               dir.file("sol.sto") + " --verify " + dir.file("verify.json") + " --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("Solve_Succeeded"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("verification: pass"), std::string::npos) << run.out;
  std::cout << "function-based paths: " << ipoptLine(run.out) << "\n";

  const MuscoRun geometry =
      runMusco("inverse " + sourcePath("examples/rajagopal80_fbp_inverse.toml") +
               " --function-based-paths \"\" --output " + dir.file("geometry.sto") + " --quiet");
  EXPECT_EQ(geometry.exitCode, 0) << geometry.out << geometry.err;
  EXPECT_NE(geometry.out.find("Solve_Succeeded"), std::string::npos) << geometry.out;
  std::cout << "geometry paths: " << ipoptLine(geometry.out) << "\n";
  EXPECT_NE(ipoptLine(run.out), ipoptLine(geometry.out));  // the option does change the problem
}

TEST(FunctionBasedPathsCommand, StaticOptimization) {
  const TempDir dir;
  const MuscoRun run = runMusco(
      "static-optimization --model " +
      sourcePath("models/rajagopal80_fbp/subject_walk_scaled.osim") + " --function-based-paths " +
      sourcePath("data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml") +
      " --kinematics " + sourcePath("data/rajagopal80_fbp/coordinates.sto") + " --external-loads " +
      sourcePath("data/rajagopal80_fbp/grf_walk.xml") +
      " --weld mtp_r --weld mtp_l --reserves 1 --allow-extra-columns --t0 0.48 --t1 1.61" +
      " --step-interval 10 --output-prefix " + dir.file("so"));
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("frames converged"), std::string::npos) << run.out;
}

TEST(FunctionBasedPathsCommand, FitPathsWritesAFileTheOtherCommandsRead) {
  const TempDir dir;
  const std::string model = sourcePath("models/rajagopal80_fbp/subject_walk_scaled.osim");
  const std::string kinematics = sourcePath("data/rajagopal80_fbp/coordinates.sto");
  const MuscoRun fit = runMusco("fit-paths --model " + model + " --kinematics " + kinematics +
                                " --weld mtp_r,mtp_l --allow-extra-columns --frame-stride 150"
                                " --samples-per-frame 8 --order 3 --quiet --output " +
                                dir.file("paths.xml"));
  ASSERT_EQ(fit.exitCode, 0) << fit.out << fit.err;
  EXPECT_NE(fit.out.find("80 of 80 muscles fitted"), std::string::npos) << fit.out;
  EXPECT_NE(fit.out.find("9 frames from 0.45 to 1.65 s (every 150 row(s)), 8 samples each"),
            std::string::npos)
      << fit.out;
  const MuscoRun geometry = runMusco("geometry --model " + model + " --kinematics " + kinematics +
                                     " --function-based-paths " + dir.file("paths.xml") +
                                     " --weld mtp_r,mtp_l --allow-extra-columns --quiet --output " +
                                     dir.file("lengths.sto"));
  EXPECT_EQ(geometry.exitCode, 0) << geometry.out << geometry.err;
}

TEST(FunctionBasedPathsCommand, InfoListsThePaths) {
  const MuscoRun run = runMusco(
      "info " + sourcePath("data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml"));
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find(": 80 path(s)"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("  /forceset/soleus_r  polynomial of order 5 in "
                         "/jointset/ankle_r/ankle_angle_r (6 coefficients, "),
            std::string::npos)
      << run.out;
}

TEST(FunctionBasedPathsCommand, BadFileIsAnInputError) {
  const TempDir dir;
  const MuscoRun run = runMusco("inverse " + sourcePath("examples/rajagopal80_fbp_inverse.toml") +
                                " --function-based-paths " + dir.file("missing.xml") +
                                " --output " + dir.file("sol.sto") + " --quiet");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find(dir.file("missing.xml") + ": cannot open the file for reading"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace musco

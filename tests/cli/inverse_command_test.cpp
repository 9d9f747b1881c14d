// `musco inverse` end to end on the bundled cases (issue 4 acceptance): the Moco-comparable
// rajagopal18 preset meets the tendon-equilibrium criterion, the gait10dof18musc gait cycle
// and the rajagopal80 study converge with both transcriptions, and bad input gets a clear
// message (exit 2, nothing written) while an infeasible problem names the coordinates.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "run_musco.hpp"
#include "time_limit_check.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::sourcePath;
using test::TempDir;

std::string example(const std::string& name) { return sourcePath("examples/" + name); }

TEST(InverseCommand, Rajagopal18PresetMeetsTheTendonEquilibriumCriterion) {
  TempDir dir;
  const std::string solution = dir.file("sol.sto"), outputs = dir.file("outputs.sto");
  const MuscoRun run = runMusco("inverse " + example("rajagopal18_inverse.toml") + " --output " +
                                solution + " --outputs " + outputs + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("Solve_Succeeded"), std::string::npos) << run.out;
  std::cout << run.out;

  const Table sol = readTable(solution);
  EXPECT_EQ(sol.metadataValue("success").value_or(""), "true");
  EXPECT_EQ(sol.numRows(), 45);  // 22 Hermite–Simpson intervals: mesh points and midpoints
  EXPECT_TRUE(sol.findColumn("/forceset/soleus_r/activation"));
  EXPECT_TRUE(sol.findColumn("/forceset/soleus_r/normalized_tendon_force"));
  EXPECT_TRUE(sol.findColumn("/forceset/soleus_r/implicitderiv_normalized_tendon_force"));
  EXPECT_TRUE(sol.findColumn("/forceset/soleus_r"));

  // For every muscle: RMS over time of (tendon force − active − passive fiber force along the
  // tendon) / Fmax below 1e-6.
  const ModelSpec spec =
      readOsim(sourcePath("models/rajagopal18/subject_walk_armless_18musc.osim"));
  const Table out = readTable(outputs);
  double worst = 0;
  std::string worstMuscle;
  for (const MuscleSpec& m : spec.muscles) {
    const std::string p = "/forceset/" + m.name + "|";
    const Eigen::VectorXd r = out.column(p + "tendon_force") -
                              out.column(p + "active_fiber_force_along_tendon") -
                              out.column(p + "passive_fiber_force_along_tendon");
    const double rms = std::sqrt(r.squaredNorm() / r.size()) / m.maxIsometricForce;
    if (rms >= worst) {
      worst = rms;
      worstMuscle = m.name;
    }
    EXPECT_LT(rms, 1e-6) << m.name;
  }
  std::cout << "worst RMS (tendon − fiber force along tendon)/Fmax: " << worst << " ("
            << worstMuscle << ")\n";
}

void expectConverges(const std::string& setup, const std::string& transcription,
                     const std::string& extra = "") {
  TempDir dir;
  const MuscoRun run = runMusco("inverse " + example(setup) + " --transcription " + transcription +
                                " --output " + dir.file("sol.sto") + " --quiet " + extra);
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("Solve_Succeeded"), std::string::npos) << run.out;
  const std::string line = run.out.substr(run.out.find("ipopt:"));
  std::cout << setup << ", " << transcription << ": " << line.substr(0, line.find('\n')) << "\n";
}

TEST(InverseCommand, Rajagopal18TrapezoidalConverges) {
  expectConverges("rajagopal18_inverse.toml", "trapezoidal");
}
TEST(InverseCommand, Gait10dofGaitCycleConvergesHermiteSimpson) {
  expectConverges("gait10dof18musc_inverse.toml", "hermite-simpson");
}
TEST(InverseCommand, Gait10dofGaitCycleConvergesTrapezoidal) {
  expectConverges("gait10dof18musc_inverse.toml", "trapezoidal");
}
TEST(InverseCommand, Rajagopal80StudyConvergesHermiteSimpson) {
  expectConverges("rajagopal80_inverse.toml", "hermite-simpson");
}
TEST(InverseCommand, Rajagopal80StudyConvergesTrapezoidal) {
  expectConverges("rajagopal80_inverse.toml", "trapezoidal");
}

std::string gaitArguments() {
  return "inverse --model " + sourcePath("models/gait10dof18musc/subject01.osim") +
         " --external-loads " + sourcePath("data/gait10dof18musc/subject01_walk_grf.xml") +
         " --filter 6 --quiet";
}

TEST(InverseCommand, MissingCoordinateIsNamed) {
  TempDir dir;
  // The IK file without its lumbar_extension column.
  Table ik = readTable(sourcePath("data/gait10dof18musc/subject01_walk_IK.mot"));
  std::string text = test::slurp(sourcePath("data/gait10dof18musc/subject01_walk_IK.mot"));
  const std::string lacking = dir.file("no_lumbar.mot");
  {
    std::ofstream f(lacking);
    std::istringstream lines(text);
    std::string line;
    bool data = false;
    while (std::getline(lines, line)) {
      if (data) line = line.substr(0, line.rfind('\t'));  // drop the last column
      if (line.rfind("time\t", 0) == 0) {
        line = line.substr(0, line.rfind('\t'));
        data = true;
      }
      f << line << "\n";
    }
  }
  const std::string output = dir.file("sol.sto");
  const MuscoRun run =
      runMusco(gaitArguments() + " --reserves 10 --kinematics " + lacking + " --output " + output);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("no_lumbar.mot"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("lumbar_extension"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST(InverseCommand, WindowOutsideTheDataIsRefused) {
  TempDir dir;
  const std::string output = dir.file("sol.sto");
  const MuscoRun run = runMusco(gaitArguments() + " --reserves 10 --kinematics " +
                                sourcePath("data/gait10dof18musc/subject01_walk_IK.mot") +
                                " --t0 2.0 --t1 3.0 --output " + output);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("must lie inside the data"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST(InverseCommand, MuscleSpanningNoCoordinateIsNamed) {
  TempDir dir;
  const std::string output = dir.file("sol.sto");
  // Welding both ankles leaves the soleus muscles (which cross the ankle only) spanning nothing.
  const MuscoRun run =
      runMusco(gaitArguments() + " --reserves 10 --weld ankle_r,ankle_l " + "--kinematics " +
               sourcePath("data/gait10dof18musc/subject01_walk_IK.mot") +
               " --allow-extra-columns --t0 0.7 --t1 0.9 --output " + output);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("soleus_r"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("spans no prescribed coordinate"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

// A solve stopped early names the constraints its last iterate violates, by muscle and time.
TEST(InverseCommand, UnfinishedSolveNamesTheViolatedConstraints) {
  TempDir dir;
  const MuscoRun run =
      runMusco(gaitArguments() + " --reserves 10 --kinematics " +
               sourcePath("data/gait10dof18musc/subject01_walk_IK.mot") +
               " --t0 0.7 --t1 0.9 --max-iterations 3 --output " + dir.file("sol.sto"));
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("Maximum_Iterations_Exceeded"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("other constraints the last iterate violates most:\n  path 'tendon "
                         "equilibrium' "),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("0.7000–0.9000 s"), std::string::npos) << run.err;
}

// --max-time stops Ipopt from its intermediate callback: a limit already passed at the first
// iteration stops there, writes that iterate with success=false and says so (exit 1).
TEST(InverseCommand, TimeLimitWritesTheLastIterateAndExitsOne) {
  TempDir dir;
  const std::string output = dir.file("sol.sto");
  const MuscoRun run = runMusco("inverse " + example("rajagopal18_inverse.toml") +
                                " --max-time 1e-9 --quiet --output " + output);
  test::expectStoppedAtTheTimeLimit(run, output, "--max-time");
  for (const std::string bad : {"0", "-1", "1e10"}) {
    const MuscoRun r = runMusco("inverse " + example("rajagopal18_inverse.toml") + " --max-time " +
                                bad + " --quiet --output " + dir.file("b.sto"));
    EXPECT_EQ(r.exitCode, 2) << bad << r.err;
    EXPECT_NE(r.err.find("error: --max-time "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(": expected a number of seconds in (0, 1e9]"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("b.sto")));
  }
}

TEST(InverseCommand, InfeasibleProblemNamesTheCoordinates) {
  TempDir dir;
  const std::string output = dir.file("sol.sto");
  // No reserves: nothing can produce the pelvis forces, whatever the muscles do.
  const MuscoRun run = runMusco(gaitArguments() + " --kinematics " +
                                sourcePath("data/gait10dof18musc/subject01_walk_IK.mot") +
                                " --t0 0.7 --t1 0.9 --max-iterations 200 --output " + output);
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("could not be matched"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("pelvis_ty"), std::string::npos) << run.err;
  // The last iterate is written, marked as failed.
  ASSERT_TRUE(std::filesystem::exists(output));
  EXPECT_EQ(readTable(output).metadataValue("success").value_or(""), "false");
}

// Muscles a tenth as strong as the model's, no reserves on the knees and ankles: the knee and
// ankle moments need more than full excitation. The message lists the muscles held at their
// upper bound 1, by name, grid points and time span, and says what to change.
TEST(InverseCommand, MusclesTooWeakAreListedAtTheirBoundsWithASuggestion) {
  TempDir dir;
  std::string model =
      test::slurp(sourcePath("models/rajagopal18/subject_walk_armless_18musc.osim"));
  int scaled = 0;
  for (size_t at = 0; (at = model.find("<max_isometric_force>", at)) != std::string::npos;) {
    at += std::string("<max_isometric_force>").size();
    const size_t end = model.find('<', at);
    const double force = std::stod(model.substr(at, end - at));
    model.replace(at, end - at, std::to_string(0.1 * force));
    ++scaled;
  }
  ASSERT_GE(scaled, 18);
  dir.write("weak.osim", model);
  const std::string output = dir.file("sol.sto");
  const MuscoRun run = runMusco(
      "inverse " + sourcePath("examples/rajagopal18_inverse.toml") + " --model " +
      dir.file("weak.osim") + " --t0 0.6 --t1 0.8 --max-iterations 300 --quiet --output " + output);
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  std::cout << run.err;
  const std::string& e = run.err;
  EXPECT_NE(e.find("variables the last iterate holds at a bound:"), std::string::npos) << e;
  // e.g. "control '/forceset/soleus_r' at its upper bound 1: 9 of 17 grid points, 0.6000–0.8000 s"
  EXPECT_NE(e.find("control '/forceset/"), std::string::npos) << e;
  EXPECT_NE(e.find("' at its upper bound 1: "), std::string::npos) << e;
  EXPECT_NE(e.find(" grid points, 0."), std::string::npos) << e;
  EXPECT_NE(e.find("muscles held at full excitation or activation cannot give more: add reserve "
                   "actuators (--reserves"),
            std::string::npos)
      << e;
  ASSERT_TRUE(std::filesystem::exists(output));
  EXPECT_EQ(readTable(output).metadataValue("success").value_or(""), "false");
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// Ipopt reads ./ipopt.opt by default; musco must not let a stray file change a solve.
TEST(InverseCommand, IgnoresAnIpoptOptionsFileInTheWorkingDirectory) {
  test::TempDir dir;
  dir.write("ipopt.opt", "max_iter 1\n");
  const std::string command = "cd \"" + dir.path().string() + "\" && \"" + MUSCO_EXE +
                              "\" inverse " +
                              test::sourcePath("examples/rajagopal18_inverse.toml") +
                              " --output sol.sto --quiet > out.txt 2>&1";
  const int status = std::system(command.c_str());
  const std::string out = test::slurp(dir.file("out.txt"));
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  EXPECT_NE(out.find("Solve_Succeeded"), std::string::npos) << out;
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

TEST(InverseCommand, ReserveRuleOptionNeedsReserves) {
  test::TempDir dir;
  const std::string output = dir.file("sol.sto");
  const test::MuscoRun run = test::runMusco(
      gaitArguments() + " --reserves-all-coordinates --kinematics " +
      test::sourcePath("data/gait10dof18musc/subject01_walk_IK.mot") + " --output " + output);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("--reserves-all-coordinates needs --reserves"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

int iterationsIn(const std::string& out) {
  const std::size_t at = out.find(" iterations, objective");
  if (at == std::string::npos) return -1;
  const std::size_t start = out.rfind(' ', at - 1);
  return std::stoi(out.substr(start + 1, at - start - 1));
}

// The inverse's own starting barrier (0.01, inverse/inverse_pipeline.cpp) and `--ipopt-option`
// overriding it: the rajagopal80 study takes 23 iterations, 28 with Ipopt's μ0 = 0.1 (the
// figures of docs/inverse.md); an option in a setup file's array applies as on the command line.
TEST(InverseCommand, IpoptOptionsOverrideMuscosSettings) {
  TempDir dir;
  const std::string study =
      example("rajagopal80_inverse.toml") + " --output " + dir.file("sol.sto") + " --quiet";
  const MuscoRun own = runMusco("inverse " + study);
  const MuscoRun ipopts = runMusco("inverse " + study + " --ipopt-option mu_init=0.1");
  ASSERT_EQ(own.exitCode, 0) << own.err;
  ASSERT_EQ(ipopts.exitCode, 0) << ipopts.err;
  EXPECT_EQ(iterationsIn(own.out), 23) << own.out;
  EXPECT_EQ(iterationsIn(ipopts.out), 28) << ipopts.out;

  // The example's own keys, its relative paths made absolute, and the option array.
  const std::string setup = test::exampleWithAbsolutePaths("rajagopal18_inverse.toml");
  dir.write("setup.toml", setup + "ipopt-option = [\"max_iter=2\", \"mu_init=0.1\"]\n");
  const MuscoRun limited = runMusco("inverse " + dir.file("setup.toml") + " --output " +
                                    dir.file("two.sto") + " --quiet");
  EXPECT_EQ(limited.exitCode, 1) << limited.out << limited.err;
  EXPECT_NE(limited.out.find("Maximum_Iterations_Exceeded"), std::string::npos) << limited.out;
  EXPECT_EQ(iterationsIn(limited.out), 2) << limited.out;
}

}  // namespace
}  // namespace musco

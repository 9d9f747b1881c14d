// `musco track` (issue 13) through the executable:
//  - torque-driven, Moco's testMocoTrack setup (walk_gait1018_subject01.osim without muscles,
//    reserves of 100, the gait10dof18musc GRFs, the state reference filtered at 6 Hz, tracking
//    weight 10, speeds tracked, 0.5–1.0 s, tolerances 1e-4): converges in explicit and implicit
//    mode to the same optimum, tracking errors and reserve forces printed;
//  - muscle-driven gait10dof18musc over a half gait cycle (reserves 10 on every coordinate):
//    converges within 2° of the reference; with tight tracking its activations come back to
//    `musco inverse`'s on the same data (the default implicit-derivative term has the
//    inverse's ratio w_ζ/w_c = 0.01);
//  - the rajagopal18 preset (compliant tendons in implicit mode) tracks within 2°;
//  - every solution replays forward (--verify, with PD gains: walking models fall open loop);
//  - --function-based-paths (paths fitted by `musco fit-paths`) in the full dynamics;
//  - bad options: exit 2, nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "../cli/run_musco.hpp"
#include "io/table_reader.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::TempDir;

std::string source(const std::string& relative) { return test::sourcePath(relative); }

bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::string torqueDriven() {
  const std::string d = source("data/gait10dof18musc/"), m = d + "reference/muscle_lengths/";
  return "track --model " + m + "walk_gait1018_subject01.osim --remove-muscles --reserves 100 " +
         "--external-loads " + d + "subject01_walk_grf.xml --states-reference " + m +
         "walk_gait1018_state_reference.mot --filter 6 --tracking-weight 10 --track-speeds " +
         "--t0 0.5 --t1 1.0 --tolerance 1e-4 --constraint-tolerance 1e-4 --quiet";
}

std::string gaitMuscles() {
  const std::string d = source("data/gait10dof18musc/");
  return "--model " + source("models/gait10dof18musc/subject01.osim") + " --reserves 10 " +
         "--external-loads " + d + "subject01_walk_grf.xml --filter 6 --t0 0.62 --t1 1.24 " +
         "--tolerance 1e-4 --constraint-tolerance 1e-4 --quiet";
}

/// "worst tracking error: X deg, Y cm" of a summary.
std::pair<double, double> worstTrackingError(const std::string& out) {
  std::smatch m;
  const std::regex re("worst tracking error: ([0-9.]+) deg, ([0-9.]+) cm");
  if (!std::regex_search(out, m, re)) {
    ADD_FAILURE() << "no tracking error in:\n" << out;
    return {1e9, 1e9};
  }
  return {std::stod(m[1]), std::stod(m[2])};
}

double headerNumber(const Table& t, const std::string& key) {
  for (const auto& [k, v] : t.metadata)
    if (k == key) return std::stod(v);
  ADD_FAILURE() << "no header key " << key;
  return NAN;
}

/// RMS over every /activation column both tables hold (same grid).
double activationRms(const Table& a, const Table& b) {
  double sum = 0;
  int count = 0;
  EXPECT_EQ(a.numRows(), b.numRows());
  for (size_t j = 0; j < a.labels.size(); ++j) {
    const std::string& label = a.labels[j];
    if (label.size() < 11 || label.compare(label.size() - 11, 11, "/activation") != 0) continue;
    const auto k = b.findColumn(label);
    if (!k) continue;
    for (Eigen::Index r = 0; r < a.data.rows() && r < b.data.rows(); ++r) {
      const double d = a.data(r, Eigen::Index(j)) - b.data(r, *k);
      sum += d * d;
      ++count;
    }
  }
  EXPECT_GT(count, 0);
  return count ? std::sqrt(sum / count) : NAN;
}

TEST(TrackCommand, TorqueDrivenMocoTrackSetupConvergesInBothDynamicsModes) {
  TempDir dir;
  double objective[2];
  int i = 0;
  for (const char* mode : {"explicit", "implicit"}) {
    const std::string out = dir.file(std::string(mode) + ".sto");
    const MuscoRun run =
        runMusco(torqueDriven() + " --dynamics " + mode + " --output " + out + " --verify " +
                 dir.file(std::string(mode) + ".json") + " --track-gains 1000,100");
    ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
    std::cout << run.out;
    EXPECT_NE(run.out.find("Solve_Succeeded"), std::string::npos);
    EXPECT_NE(run.out.find("reserve_jointset_ankle_l_ankle_angle_l RMS"), std::string::npos);
    // Replayed forward with small PD forces (at most 0.17 N·m against reserve torques of up to
    // 107 N·m): every state within the drift tolerance.
    EXPECT_NE(run.out.find("verification: pass"), std::string::npos) << run.out << run.err;
    const auto [degrees, cm] = worstTrackingError(run.out);
    EXPECT_LT(degrees, 0.04);  // measured 0.0266°
    EXPECT_LT(cm, 0.09);       // measured 0.0621 cm
    const Table t = readTable(out);
    EXPECT_EQ(headerNumber(t, "num_states"), 20);
    EXPECT_EQ(headerNumber(t, "num_controls"), 10);
    EXPECT_EQ(t.numRows(), 51u);  // 25 Hermite–Simpson intervals of 0.02 s
    EXPECT_TRUE(t.findColumn("/jointset/knee_r/knee_angle_r/speed").has_value());
    objective[i++] = headerNumber(t, "objective");
  }
  std::printf("torque-driven objective: explicit %.10g, implicit %.10g\n", objective[0],
              objective[1]);
  EXPECT_LT(std::abs(objective[1] / objective[0] - 1), 2e-5);  // measured 8.4e-6
}

TEST(TrackCommand, MuscleDrivenGaitTracksWithin2DegreesAndTightlyGivesTheInverseBack) {
  TempDir dir;
  const std::string d = source("data/gait10dof18musc/");
  const std::string reference = " --states-reference " + d + "subject01_walk_IK.mot";
  // MocoTrack's weights: converges within 2° of the reference.
  MuscoRun run = runMusco("track " + gaitMuscles() + reference +
                          " --tracking-weight 10 --track-speeds --dynamics implicit --output " +
                          dir.file("track.sto") + " --outputs " + dir.file("outputs.sto") +
                          " --verify " + dir.file("track.json") + " --track-gains 1000,100");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("verification: pass"), std::string::npos);
  const auto [degrees, cm] = worstTrackingError(run.out);
  EXPECT_LT(degrees, 0.2);  // measured 0.151° (acceptance: 2°)
  EXPECT_LT(cm, 0.65);      // measured 0.575 cm (pelvis translation)
  {  // The outputs agree with the solution: F_T = Fmax F̃T, and the summary's tracking error.
    const Table sol = readTable(dir.file("track.sto")), out = readTable(dir.file("outputs.sto"));
    const auto ft = out.findColumn("/forceset/soleus_r|tendon_force");
    const auto nft = sol.findColumn("/forceset/soleus_r/normalized_tendon_force");
    const auto tx = out.findColumn("/jointset/ground_pelvis/pelvis_tx|tracking_error");
    ASSERT_TRUE(ft && nft && tx);
    ASSERT_EQ(out.numRows(), sol.numRows());
    const double fmax = out.data(0, *ft) / sol.data(0, *nft);
    for (Eigen::Index k = 0; k < out.data.rows(); ++k)
      EXPECT_NEAR(out.data(k, *ft), fmax * sol.data(k, *nft), 1e-9 * fmax);
    EXPECT_NEAR(fmax, 5137.0, 1e-6);  // soleus_r's max_isometric_force in subject01.osim
    EXPECT_NEAR(100 * out.data.col(*tx).cwiseAbs().maxCoeff(), cm, 1e-4);
  }
  // The inverse on the same data and grid.
  run = runMusco("inverse " + gaitMuscles() + " --kinematics " + d + "subject01_walk_IK.mot" +
                 " --output " + dir.file("inverse.sto"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const Table inverse = readTable(dir.file("inverse.sto"));
  const double loose = activationRms(readTable(dir.file("track.sto")), inverse);
  // Tight tracking (the default w_ζ/w_c = 0.01 is the inverse's ratio): nearly the inverse.
  run = runMusco("track " + gaitMuscles() + reference +
                 " --tracking-weight 10000 --track-speeds --dynamics implicit "
                 "--initial-guess inverse --output " +
                 dir.file("tight.sto"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  const double tight = activationRms(readTable(dir.file("tight.sto")), inverse);
  std::printf("activation RMS against musco inverse: tracking weight 10 %.4f, 1e4 %.4f\n", loose,
              tight);
  EXPECT_LT(loose, 0.025);  // measured 0.0201
  EXPECT_LT(tight, 0.013);  // measured 0.0103 (0.094 without the ζ term)
}

TEST(TrackCommand, Rajagopal18PresetTracksWithin2Degrees) {
  TempDir dir;
  const MuscoRun run = runMusco(
      "track --model " + source("models/rajagopal18/subject_walk_armless_18musc.osim") +
      " --states-reference " + source("data/rajagopal18/subject_walk_armless_coordinates.mot") +
      " --external-loads " + source("data/rajagopal18/subject_walk_armless_external_loads.xml") +
      " --weld subtalar_r,subtalar_l,mtp_r,mtp_l --ignore-passive --filter 6 "
      "--allow-extra-columns --t0 0.45 --t1 1.0 --mesh-interval 0.025 --tolerance 1e-4 "
      "--constraint-tolerance 1e-4 --tracking-weight 10 --track-speeds --dynamics implicit "
      "--quiet --output " +
      dir.file("r18.sto") + " --verify " + dir.file("r18.json") + " --track-gains 1000,100");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  const auto [degrees, cm] = worstTrackingError(run.out);
  EXPECT_NE(run.out.find("verification: pass"), std::string::npos);
  EXPECT_LT(degrees, 0.01);  // measured 0.0056° (acceptance: 2°)
  EXPECT_LT(cm, 0.08);       // measured 0.0658 cm
}

// --function-based-paths in the full-dynamics path: gait10dof18musc's paths fitted by
// `musco fit-paths` around the tracked window, then the first 0.2 s tracked with them and with
// the GeometryPaths: both converge, to objectives that differ (the option changes the problem)
// by what the fit's sub-millimetre errors allow.
TEST(TrackCommand, FunctionBasedPathsInTheFullDynamics) {
  const TempDir dir;
  const std::string d = source("data/gait10dof18musc/");
  const MuscoRun fit =
      runMusco("fit-paths --model " + source("models/gait10dof18musc/subject01.osim") +
               " --kinematics " + d + "subject01_walk_IK.mot --t0 0.62 --t1 " +
               "1.24 --quiet --output " + dir.file("paths.xml"));
  ASSERT_EQ(fit.exitCode, 0) << fit.out << fit.err;
  EXPECT_NE(fit.out.find("18 of 18 muscles fitted"), std::string::npos) << fit.out;
  const std::string track =
      "track --model " + source("models/gait10dof18musc/subject01.osim") + " --reserves 10 " +
      "--external-loads " + d + "subject01_walk_grf.xml --filter 6 --t0 0.62 --t1 0.82 " +
      "--tolerance 1e-4 --constraint-tolerance 1e-4 --quiet --states-reference " + d +
      "subject01_walk_IK.mot --tracking-weight 10 --track-speeds --dynamics implicit --output ";
  const MuscoRun polynomial =
      runMusco(track + dir.file("fbp.sto") + " --function-based-paths " + dir.file("paths.xml"));
  const MuscoRun geometry = runMusco(track + dir.file("geometry.sto"));
  ASSERT_EQ(polynomial.exitCode, 0) << polynomial.out << polynomial.err;
  ASSERT_EQ(geometry.exitCode, 0) << geometry.out << geometry.err;
  const Table a = readTable(dir.file("fbp.sto")), b = readTable(dir.file("geometry.sto"));
  const double objectiveA = headerNumber(a, "objective"), objectiveB = headerNumber(b, "objective");
  const double activations = activationRms(a, b);
  std::printf(
      "track, 0.62-0.82 s: objective %.10g with fitted paths, %.10g with GeometryPaths; "
      "activations %.4f RMS apart\n",
      objectiveA, objectiveB, activations);
  EXPECT_NE(objectiveA, objectiveB);
  // Measured 2026-12-21: 0.002026971145 and 0.002027551336 (2.9e-4 relative), activations
  // 0.0017 RMS apart. Bounded at ×2.
  EXPECT_LT(std::abs(objectiveA / objectiveB - 1), 6e-4);
  EXPECT_LT(activations, 0.0034);
}

TEST(TrackCommand, SetupFileWeightsAndAPreviousSolutionAsGuess) {
  TempDir dir;
  // The bundled setup file is the command line of the torque-driven test.
  MuscoRun run = runMusco("track " + source("examples/gait10dof_torque_track.toml") +
                          " --quiet --output " + dir.file("file.sto"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  run = runMusco(torqueDriven() + " --output " + dir.file("args.sto"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const Table file = readTable(dir.file("file.sto")), args = readTable(dir.file("args.sto"));
  EXPECT_EQ(headerNumber(file, "objective"), headerNumber(args, "objective"));
  const double iterations = headerNumber(args, "num_iterations");
  // A weight of 100 on pelvis_tx's value tracks it closer than the default 1.
  const auto pelvisTx = [](const std::string& out) {
    std::smatch m;
    const std::regex re("pelvis_tx +RMS +([0-9.]+) cm");
    return std::regex_search(out, m, re) ? std::stod(m[1]) : 1e9;
  };
  const double before = pelvisTx(run.out);
  run = runMusco(torqueDriven() + " --weight /jointset/ground_pelvis/pelvis_tx/value=100" +
                 " --output " + dir.file("weighted.sto"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const double after = pelvisTx(run.out);
  std::printf("pelvis_tx RMS tracking error: weight 1 %.4f cm, 100 %.4f cm\n", before, after);
  EXPECT_LT(after, 0.5 * before);
  // The solution as the guess of the same problem: in no more iterations, to the same optimum
  // within what tolerance 1e-4 leaves (measured: 3.6e-4 relative lower from the warm start).
  run = runMusco(torqueDriven() + " --initial-guess " + dir.file("args.sto") + " --output " +
                 dir.file("again.sto"));
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const Table again = readTable(dir.file("again.sto"));
  EXPECT_LE(headerNumber(again, "num_iterations"), iterations);
  const double relative = headerNumber(again, "objective") / headerNumber(args, "objective") - 1;
  std::printf("warm start: objective %+.2e relative\n", relative);
  EXPECT_LT(std::abs(relative), 1e-3);
}

TEST(TrackCommand, BadOptionsExit2AndWriteNothing) {
  TempDir dir;
  const std::string out = dir.file("never.sto");
  const std::pair<std::string, std::string> cases[] = {
      {" --dynamics semi", "--dynamics: expected explicit or implicit"},
      {" --hessian bfgs", "--hessian: expected"},
      {" --weight knee_angle_r", "expected STATE=WEIGHT"},
      {" --weight /jointset/knee_r/nope/value=2", "is no tracked state"},
      {" --control-weight=-1", "--control-weight must be"},
  };
  for (const auto& [option, message] : cases) {
    const MuscoRun run = runMusco(torqueDriven() + option + " --output " + out);
    EXPECT_EQ(run.exitCode, 2) << option << "\n" << run.out << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << option << ": " << run.err;
    EXPECT_FALSE(exists(out)) << option;
  }
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// Per-state weights from a setup file's array arrive as one comma-separated value, which
// --weight splits: the second entry is judged on its own (before, the two were read as one
// state "hip_flexion_r=2,bogus_coordinate" of weight 1).
TEST(TrackCommand, WeightArrayInASetupFileIsSplit) {
  TempDir dir;
  const std::string setup = test::exampleWithAbsolutePaths("gait10dof18musc_track.toml");
  dir.write("setup.toml", setup + "weight = [\"hip_flexion_r=2\", \"bogus_coordinate=1\"]\n");
  const MuscoRun run =
      runMusco("track " + dir.file("setup.toml") + " --output " + dir.file("t.sto") + " --quiet");
  EXPECT_EQ(run.exitCode, 2) << run.err;
  EXPECT_NE(run.err.find("--weight: 'bogus_coordinate' is no tracked state"), std::string::npos)
      << run.err;
  EXPECT_FALSE(std::ifstream(dir.file("t.sto")).good());
}

}  // namespace
}  // namespace musco

#include <nlohmann/json.hpp>

namespace musco {
namespace {

// --verify-solution replays a solution written earlier on the case the same options build:
// the report equals the one --verify wrote after the solve (but for the simulation's wall
// clock), without solving again; it needs --verify, writes nothing else, and a solution of
// another problem is an input error naming its file.
TEST(TrackCommand, VerifySolutionReplaysAWrittenSolution) {
  TempDir dir;
  const std::string sol = dir.file("sol.sto");
  MuscoRun run = runMusco(torqueDriven() + " --output " + sol + " --verify " + dir.file("a.json"));
  ASSERT_TRUE(exists(sol)) << run.out << run.err;
  run = runMusco(torqueDriven() + " --verify-solution " + sol + " --verify " + dir.file("b.json"));
  EXPECT_EQ(run.out.find("ipopt:"), std::string::npos) << run.out;  // nothing solved
  auto report = [&](const char* name) {
    nlohmann::json j = nlohmann::json::parse(test::slurp(dir.file(name)));
    EXPECT_GT(j["forward"]["seconds"].get<double>(), 0) << name;
    j["forward"].erase("seconds");
    return j;
  };
  EXPECT_EQ(report("a.json"), report("b.json"));
  EXPECT_EQ(dir.entries().size(), 3u);  // sol.sto, a.json, b.json

  const std::string never = dir.file("never.json");
  for (const std::string& bad :
       {" --verify-solution " + sol,
        " --verify-solution " + sol + " --verify " + never + " --output " + dir.file("x.sto")}) {
    run = runMusco(torqueDriven() + bad);
    EXPECT_EQ(run.exitCode, 2) << bad << "\n" << run.out << run.err;
    EXPECT_FALSE(exists(never)) << bad;
  }
  // A solution of another problem: with the muscles kept, their states are not in the file.
  std::string withMuscles = torqueDriven();
  withMuscles.erase(withMuscles.find(" --remove-muscles"), std::string(" --remove-muscles").size());
  run = runMusco(withMuscles + " --verify-solution " + sol + " --verify " + never);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("sol.sto"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("/forceset/hamstrings_r"), std::string::npos) << run.err;
  EXPECT_FALSE(exists(never));
}

}  // namespace
}  // namespace musco

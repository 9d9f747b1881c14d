// `musco inverse --verify R.json --forward` and `musco verify --track-gains KP,KD` (issue 6
// item 2) on the gait10dof18musc cycle: the open-loop forward simulation integrates and reports
// per-coordinate drift; with PD tracking (1000, 100) the drift at the end is far smaller. The
// forward part never changes the verdict. Bad gains are a command-line error.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "forward_json.hpp"
#include "run_musco.hpp"

namespace musco {
namespace {

using test::earliest;
using test::MuscoRun;
using test::runMusco;
using test::sourcePath;
using test::TempDir;
using test::worstAbs;

TEST(VerifyForwardCommand, Gait10dofDriftsOpenLoopAndTracksWithGains) {
  TempDir dir;
  const std::string setup = sourcePath("examples/gait10dof18musc_inverse.toml");
  const std::string open = dir.file("open.json"), tracked = dir.file("tracked.json");
  const MuscoRun run = runMusco("inverse " + setup + " --output " + dir.file("sol.sto") +
                                " --verify " + open + " --forward --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("forward simulation"), std::string::npos);
  const nlohmann::json o = nlohmann::json::parse(test::slurp(open)).at("forward");
  EXPECT_TRUE(o.at("track_gains").is_null());
  EXPECT_TRUE(o.contains("drift_time_exceeding_threshold"));
  EXPECT_GT(o.at("statistics").at("steps").get<long>(), 0);

  const MuscoRun run2 = runMusco("verify " + setup + " --solution " + dir.file("sol.sto") +
                                 " --output " + tracked + " --track-gains 1000,100 --quiet");
  EXPECT_EQ(run2.exitCode, 0) << run2.out << run2.err;
  std::cout << run2.out;
  const nlohmann::json t = nlohmann::json::parse(test::slurp(tracked)).at("forward");
  ASSERT_TRUE(t.at("succeeded").get<bool>()) << t.dump(2);
  EXPECT_EQ(t.at("track_gains").at("kp").get<double>(), 1000);
  // Open loop the cycle falls (stopped past 30°, drift_end null): compare the worst drift over
  // the time each run reached.
  const double openWorst = worstAbs(o, "drift_max"), trackedWorst = worstAbs(t, "drift_max");
  const double trackedEnd = worstAbs(t, "drift_end");
  std::cout << "gait10dof18musc worst |drift|: open loop " << openWorst
            << " rad up to t = " << o.at("reached_time").get<double>()
            << (o.at("stopped").is_null() ? std::string()
                                          : " (" + o.at("stopped").get<std::string>() + ")")
            << "; tracked (1000, 100) " << trackedWorst << " rad, " << trackedEnd
            << " rad at the end; worst PD force rms " << worstAbs(t, "tracking_force_rms")
            << ", max " << worstAbs(t, "tracking_force_max") << "\n";
  EXPECT_LT(trackedWorst * 100, openWorst);
  EXPECT_LT(trackedEnd, 1e-3);
  // The README's figures: open loop within 1° (1 cm) for 0.45 s of the cycle (t0 = 0.62 s);
  // tracked with (1000, 100) within 0.003° using at most 0.32 N·m.
  const double openWithin = earliest(o, "drift_time_exceeding_threshold") - 0.62;
  std::cout << "open loop within the 1° / 1 cm threshold for " << openWithin << " s\n";
  EXPECT_NEAR(openWithin, 0.45, 0.025);
  EXPECT_LT(trackedWorst, 0.003 * M_PI / 180);
  EXPECT_LT(worstAbs(t, "tracking_force_max"), 0.32);
  // The forward model is the inverse problem's: the solution balances it at the grid points.
  std::cout << "forward model vs force balance at the grid points: "
            << worstAbs(t, "balance_residual_max") << " (N·m or N)\n";
  EXPECT_LT(worstAbs(t, "balance_residual_max"), 1.8e-11);  // README: at most 6e-12 (×3)
}

// The rajagopal18 preset: balanced at the grid points through the forward model, and open loop
// within 1° (1 cm) for 0.24 s of the window (t0 = 0.45 s), the README's figures.
TEST(VerifyForwardCommand, Rajagopal18PresetBalancesAndDriftsOpenLoop) {
  TempDir dir;
  const std::string report = dir.file("forward.json");
  const MuscoRun run =
      runMusco("inverse " + sourcePath("examples/rajagopal18_inverse.toml") + " --output " +
               dir.file("sol.sto") + " --verify " + report + " --forward --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  const nlohmann::json f = nlohmann::json::parse(test::slurp(report)).at("forward");
  const double within = earliest(f, "drift_time_exceeding_threshold") - 0.45;
  std::cout << "rajagopal18: balance residual " << worstAbs(f, "balance_residual_max")
            << ", open loop within the threshold for " << within << " s\n";
  EXPECT_LT(worstAbs(f, "balance_residual_max"), 1.8e-11);  // README: at most 6e-12 (×3)
  EXPECT_NEAR(within, 0.24, 0.025);
}

// OpenSim's static-optimization reference model carries non-muscle forces the inverse problem
// now includes: PointActuators FX/FY and TorqueActuator MZ on the pelvis (their generalized
// force per unit control depends on the state) and the ankle CoordinateLimitForce (passive, up
// to ~200 N·m here). The forward model recomputes them its own way at every grid point; the
// solution must balance it there too.
TEST(VerifyForwardCommand, PointTorqueActuatorsAndLimitForceBalanceInBothModels) {
  TempDir dir;
  const std::string d = sourcePath("data/gait10dof18musc/reference/static_optimization/");
  const std::string options = "--model " + d + "subject01_adjusted_spring.osim --kinematics " + d +
                              "walk_subject01_Kinematics_q.sto --external-loads " + d +
                              "externalForces.xml --t0 0.5 --t1 1.3";
  const std::string report = dir.file("r.json");
  const MuscoRun run = runMusco("inverse " + options + " --output " + dir.file("sol.sto") +
                                " --verify " + report + " --forward --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("18 muscles, 10 other actuators"), std::string::npos) << run.out;
  EXPECT_EQ(run.err.find("CoordinateLimitForce"), std::string::npos) << run.err;
  const nlohmann::json f = nlohmann::json::parse(test::slurp(report)).at("forward");
  std::cout << "spring model: forward model vs force balance at the grid points: "
            << worstAbs(f, "balance_residual_max") << " (N·m or N)\n";
  EXPECT_LT(worstAbs(f, "balance_residual_max"), 1e-6);
}

TEST(VerifyForwardCommand, BadGainsAreACommandLineError) {
  TempDir dir;
  const MuscoRun run =
      runMusco("verify " + sourcePath("examples/gait10dof18musc_inverse.toml") + " --solution " +
               dir.file("none.sto") + " --output " + dir.file("r.json") + " --track-gains 1000");
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("KP,KD"), std::string::npos) << run.err;
  // Without --verify, `inverse --forward` would do nothing: refused.
  const MuscoRun run2 = runMusco("inverse " + sourcePath("examples/gait10dof18musc_inverse.toml") +
                                 " --output " + dir.file("sol.sto") + " --forward");
  EXPECT_EQ(run2.exitCode, 2) << run2.out << run2.err;
  EXPECT_NE(run2.err.find("--verify"), std::string::npos) << run2.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("sol.sto")));
}

}  // namespace
}  // namespace musco

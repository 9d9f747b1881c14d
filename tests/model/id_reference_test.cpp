// Acceptance: musco's inverse dynamics against OpenSim's InverseDynamicsTool outputs
// (data/*/reference). Criterion per coordinate: RMS(τ_musco − τ_OpenSim) < 0.5% of the
// coordinate's peak |τ_OpenSim|. Every figure is printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "io/external_loads.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/inverse_dynamics.hpp"

namespace musco {
namespace {

const std::string kRoot = MUSCO_SOURCE_DIR;

struct Case {
  std::string model, coordinates, loads, reference;
  double t0, t1;
  double maxDiff = 0;   ///< > 0: also every value within this (N·m or N)
  double maxRatio = 0;  ///< > 0: also every column's RMS difference within this × its peak
};

void compareWithReference(const Case& c) {
  const ModelSpec spec = readOsim(kRoot + "/" + c.model);
  const SimbodyModel model(spec);
  KinematicsOptions options;
  options.lowpassCutoffHz = 6.0;
  options.allowExtraColumns = true;
  const PrescribedKinematics kinematics(readTable(kRoot + "/" + c.coordinates), spec, options);
  const AppliedLoads loads(readExternalLoads(kRoot + "/" + c.loads), spec);
  const Table reference = readTable(kRoot + "/" + c.reference);

  const auto start = std::chrono::steady_clock::now();
  const Table tau =
      solveInverseDynamics(model, kinematics, &loads, kinematics.selectFrames(c.t0, c.t1));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s: %zu frames in %.2f ms\n", c.reference.c_str(), tau.time.size(), ms);

  ASSERT_EQ(tau.numRows(), reference.numRows());
  double worstTime = 0;
  for (Eigen::Index i = 0; i < tau.numRows(); ++i)
    worstTime = std::max(worstTime, std::abs(tau.time[i] - reference.time[i]));
  std::printf("  worst frame time difference %.3g s\n", worstTime);
  EXPECT_LT(worstTime, 1e-7);  // the reference prints 8 decimals

  ASSERT_EQ(tau.numColumns(), reference.numColumns());
  for (Eigen::Index j = 0; j < tau.numColumns(); ++j) {
    const std::string& label = tau.labels[j];
    const Eigen::VectorXd expected = reference.column(label);
    const Eigen::VectorXd diff = tau.data.col(j) - expected;
    const double rms = std::sqrt(diff.squaredNorm() / diff.size());
    const double peak = expected.cwiseAbs().maxCoeff();
    std::printf("  %-28s RMS diff %10.3e  peak |ref| %10.4f  ratio %.2e  max diff %.3e\n",
                label.c_str(), rms, peak, rms / peak, diff.cwiseAbs().maxCoeff());
    EXPECT_LT(rms, 0.005 * peak) << label;
    if (c.maxRatio > 0) EXPECT_LT(rms, c.maxRatio * peak) << label;
    if (c.maxDiff > 0) {
      EXPECT_LT(diff.cwiseAbs().maxCoeff(), c.maxDiff) << label;
    }
  }
}

TEST(IdReference, Gait10dof18muscMatchesOpenSim) {
  compareWithReference({"data/gait10dof18musc/reference/subject01_pipeline.osim",
                        "data/gait10dof18musc/subject01_walk_IK.mot",
                        "data/gait10dof18musc/subject01_walk_grf.xml",
                        "data/gait10dof18musc/reference/subject01_walk_ID.sto", 0.0, 2.5,
                        // README: 1.4e-6 of the peak (pelvis_tilt, 6.7e-5 N·m RMS); ×3.
                        0, 4.2e-6});
}

TEST(IdReference, Rajagopal18MatchesOpenSim) {
  compareWithReference({"models/rajagopal18/subject_walk_armless_18musc.osim",
                        "data/rajagopal18/subject_walk_armless_coordinates.mot",
                        "data/rajagopal18/subject_walk_armless_external_loads.xml",
                        "data/rajagopal18/reference/opensim_id.sto", 0.3, 1.2,
                        // The same model as OpenSim 4.5.1's once its 3.x joint frames and
                        // inertias are rounded as OpenSim's upgrade does (io/
                        // osim_upgrade_precision.hpp): equal to the reference's 8 decimals
                        // (max 1.2e-8 N on 1017 N; 3.5e-4 N·m before the rounding).
                        2e-8});
}

}  // namespace
}  // namespace musco

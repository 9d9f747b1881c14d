// `musco fit-paths` (model/path_fitting): polynomials fitted to rajagopal80_fbp's GeometryPaths
// around the example motion with the command's defaults (97 frames, every 14th row; 25
// Latin-hypercube samples each within ±10°; order 2–6 by tolerance). The worst errors on the
// held-out samples and on the motion's 1350 frames are printed and pinned; the written file
// reads back to the same polynomials, and the fit is the same run after run.
#include "model/path_fitting.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "common/error.hpp"
#include "io/function_based_paths.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/joint_welds.hpp"

namespace musco {
namespace {

const std::string kSource = MUSCO_SOURCE_DIR;

struct Fit {
  ModelSpec spec;
  PathFitResult result;
};

Fit fitExample(const PathFitOptions& options, int stride) {
  Fit f;
  f.spec = readOsim(kSource + "/models/rajagopal80_fbp/subject_walk_scaled.osim");
  weldJoints(f.spec, {"mtp_r", "mtp_l"});
  KinematicsOptions k;
  k.allowExtraColumns = true;
  const PrescribedKinematics kin(readTable(kSource + "/data/rajagopal80_fbp/coordinates.sto"),
                                 f.spec, k);
  std::vector<double> frames, motion;
  const std::vector<int> rows = kin.selectFrames(kin.fileStartTime(), kin.fileEndTime());
  for (size_t i = 0; i < rows.size(); ++i) {
    motion.push_back(kin.rowTimes()[rows[i]]);
    if (i % stride == 0) frames.push_back(motion.back());
  }
  f.result = fitFunctionBasedPaths(f.spec, kin, frames, motion, options);
  return f;
}

TEST(PathFitting, Rajagopal80WithTheCommandDefaults) {
  const Fit f = fitExample(PathFitOptions{}, 14);
  const PathFitResult& r = f.result;
  EXPECT_EQ(r.frames, 97);
  EXPECT_EQ(r.trainingSamples, 1940);
  EXPECT_EQ(r.heldOutSamples, 485);
  ASSERT_EQ(r.paths.size(), 80u);
  PathFitErrors heldOut, motion;
  std::string worstHeldOut, worstMotion, worstLengthRms, worstMomentArmRms;
  for (const FittedPath& p : r.paths) {
    const std::string& name = f.spec.muscles[p.muscle].name;
    if (p.heldOut.lengthMax > heldOut.lengthMax) worstHeldOut = name;
    if (p.motion.lengthMax > motion.lengthMax) worstMotion = name;
    heldOut.lengthMax = std::max(heldOut.lengthMax, p.heldOut.lengthMax);
    heldOut.momentArmMax = std::max(heldOut.momentArmMax, p.heldOut.momentArmMax);
    motion.lengthMax = std::max(motion.lengthMax, p.motion.lengthMax);
    motion.momentArmMax = std::max(motion.momentArmMax, p.motion.momentArmMax);
    if (p.heldOut.lengthRms > heldOut.lengthRms) worstLengthRms = name;
    if (p.heldOut.momentArmRms > heldOut.momentArmRms) worstMomentArmRms = name;
    heldOut.lengthRms = std::max(heldOut.lengthRms, p.heldOut.lengthRms);
    heldOut.momentArmRms = std::max(heldOut.momentArmRms, p.heldOut.momentArmRms);
  }
  // Issue #18's criterion: held-out RMS < 1 mm (lengths), < 2 mm (moment arms), per muscle.
  std::printf("fit-paths defaults: worst held-out RMS per muscle: length %.3f mm (%s), moment arm "
              "%.3f mm (%s)\n",
              1e3 * heldOut.lengthRms, worstLengthRms.c_str(), 1e3 * heldOut.momentArmRms,
              worstMomentArmRms.c_str());
  // Measured 2026-12-20: 2.006 mm (gaslat_r: the 1 mm is not met, by the two-wrap
  // gastrocnemius), 1.553 mm (glmax1_r: met). Pinned, ±2 %.
  EXPECT_NEAR(1e3 * heldOut.lengthRms, 2.006, 0.02 * 2.006);
  EXPECT_NEAR(1e3 * heldOut.momentArmRms, 1.553, 0.02 * 1.553);
  std::printf(
      "fit-paths defaults: held-out worst length %.3f mm (%s), moment arm %.3f mm; on the "
      "motion worst length %.3f mm (%s), moment arm %.3f mm\n",
      1e3 * heldOut.lengthMax, worstHeldOut.c_str(), 1e3 * heldOut.momentArmMax,
      1e3 * motion.lengthMax, worstMotion.c_str(), 1e3 * motion.momentArmMax);
  // Pinned (README), ±2 %.
  EXPECT_NEAR(1e3 * heldOut.lengthMax, 4.396, 0.02 * 4.396);
  EXPECT_NEAR(1e3 * heldOut.momentArmMax, 13.119, 0.02 * 13.119);
  EXPECT_NEAR(1e3 * motion.lengthMax, 3.939, 0.02 * 3.939);
  EXPECT_NEAR(1e3 * motion.momentArmMax, 2.092, 0.02 * 2.092);

  // The file reads back to the very same polynomials.
  ModelSpec written = f.spec;
  for (const FittedPath& p : r.paths) written.muscles[p.muscle].functionBasedPath = p.path;
  ModelSpec read = f.spec;
  EXPECT_EQ(applyFunctionBasedPathSetString(formatFunctionBasedPathSet(written), "fit.xml", read),
            80);
  for (const FittedPath& p : r.paths) {
    const FunctionBasedPathSpec& back = *read.muscles[p.muscle].functionBasedPath;
    EXPECT_EQ(back.coordinates, p.path.coordinates);
    EXPECT_EQ(back.length.order, p.path.length.order);
    EXPECT_EQ(back.length.coefficients, p.path.length.coefficients);
  }
}

TEST(PathFitting, FixedOrderIsDeterministic) {
  PathFitOptions o;
  o.order = 3;
  o.samplesPerFrame = 8;
  const Fit a = fitExample(o, 150), b = fitExample(o, 150);
  ASSERT_EQ(a.result.paths.size(), b.result.paths.size());
  for (size_t i = 0; i < a.result.paths.size(); ++i) {
    EXPECT_EQ(a.result.paths[i].path.length.order, 3);
    EXPECT_EQ(a.result.paths[i].path.length.coefficients,
              b.result.paths[i].path.length.coefficients);
  }
}

TEST(PathFitting, RefusesFunctionBasedPaths) {
  ModelSpec spec = readOsim(kSource + "/models/rajagopal80_fbp/subject_walk_scaled.osim");
  applyFunctionBasedPathSet(
      kSource + "/data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml", spec);
  weldJoints(spec, {"mtp_r", "mtp_l"});
  KinematicsOptions k;
  k.allowExtraColumns = true;
  const PrescribedKinematics kin(readTable(kSource + "/data/rajagopal80_fbp/coordinates.sto"), spec,
                                 k);
  try {
    fitFunctionBasedPaths(spec, kin, {0.5}, {0.5}, PathFitOptions{});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("already has a FunctionBasedPath"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace musco

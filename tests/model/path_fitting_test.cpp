// `musco fit-paths` (model/path_fitting): polynomials fitted to rajagopal80_fbp's GeometryPaths
// around the example motion with the command's defaults (97 frames, every 14th row; 25
// Latin-hypercube samples each within ±10°; order 2–6 by tolerance; moment arms −dL/dq). The
// worst errors on the held-out samples and on the motion's 1350 frames are printed and pinned,
// with PolynomialPathFitter's moment-arm targets too; the written file reads back to the same
// polynomials, and the fit is the same run after run.
#include "model/path_fitting.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>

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

struct Worst {
  PathFitErrors heldOut, motion;  ///< each field the largest over the muscles
  std::string lengthRms, momentArmRms, openSimMomentArmRms, lengthMax, motionLengthMax;
};

Worst worstOf(const Fit& f) {
  Worst w;
  const auto larger = [&](double value, double& worst, std::string& who, const FittedPath& p) {
    if (value > worst) {
      worst = value;
      who = f.spec.muscles[p.muscle].name;
    }
  };
  std::string ignored;
  for (const FittedPath& p : f.result.paths) {
    larger(p.heldOut.lengthRms, w.heldOut.lengthRms, w.lengthRms, p);
    larger(p.heldOut.momentArmRms, w.heldOut.momentArmRms, w.momentArmRms, p);
    larger(p.heldOut.openSimMomentArmRms, w.heldOut.openSimMomentArmRms, w.openSimMomentArmRms, p);
    larger(p.heldOut.lengthMax, w.heldOut.lengthMax, w.lengthMax, p);
    larger(p.heldOut.momentArmMax, w.heldOut.momentArmMax, ignored, p);
    larger(p.motion.lengthMax, w.motion.lengthMax, w.motionLengthMax, p);
    larger(p.motion.momentArmMax, w.motion.momentArmMax, ignored, p);
  }
  return w;
}

const FittedPath& pathOf(const Fit& f, const std::string& muscle) {
  for (const FittedPath& p : f.result.paths)
    if (f.spec.muscles[p.muscle].name == muscle) return p;
  throw std::runtime_error("no fitted path for " + muscle);
}

TEST(PathFitting, Rajagopal80WithTheCommandDefaults) {
  const Fit f = fitExample(PathFitOptions{}, 14);
  const PathFitResult& r = f.result;
  EXPECT_EQ(r.frames, 97);
  EXPECT_EQ(r.trainingSamples, 1940);
  EXPECT_EQ(r.heldOutSamples, 485);
  ASSERT_EQ(r.paths.size(), 80u);
  const Worst w = worstOf(f);
  std::printf(
      "fit-paths defaults (moment arms -dL/dq): worst held-out RMS per muscle: length %.3f mm "
      "(%s), moment arm %.3f mm (%s); against OpenSim's unit-tension moment arms %.3f mm (%s)\n",
      1e3 * w.heldOut.lengthRms, w.lengthRms.c_str(), 1e3 * w.heldOut.momentArmRms,
      w.momentArmRms.c_str(), 1e3 * w.heldOut.openSimMomentArmRms, w.openSimMomentArmRms.c_str());
  // Issue #18's criterion: held-out RMS < 1 mm (lengths), < 2 mm (moment arms), per muscle.
  EXPECT_LT(w.heldOut.lengthRms, 1e-3);
  EXPECT_LT(w.heldOut.momentArmRms, 2e-3);
  // Measured 2026-12-21: 0.612 mm and 1.697 mm, both glmax1_r (its wrap engages within the
  // samples: held-out largest errors 3.97 mm and 13.3 mm); OpenSim's moment arms 7.51 mm
  // (gaslat_r). Pinned, ±2 %.
  EXPECT_EQ(w.lengthRms, "glmax1_r");
  EXPECT_NEAR(1e3 * w.heldOut.lengthRms, 0.612, 0.02 * 0.612);
  EXPECT_NEAR(1e3 * w.heldOut.momentArmRms, 1.697, 0.02 * 1.697);
  EXPECT_EQ(w.openSimMomentArmRms, "gaslat_r");
  EXPECT_NEAR(1e3 * w.heldOut.openSimMomentArmRms, 7.508, 0.02 * 7.508);
  const FittedPath& gaslat = pathOf(f, "gaslat_r");
  std::printf("  gaslat_r: held-out RMS length %.3f mm, moment arm %.3f mm (OpenSim's %.3f mm)\n",
              1e3 * gaslat.heldOut.lengthRms, 1e3 * gaslat.heldOut.momentArmRms,
              1e3 * gaslat.heldOut.openSimMomentArmRms);
  EXPECT_NEAR(1e3 * gaslat.heldOut.lengthRms, 0.046, 0.005);
  EXPECT_NEAR(1e3 * gaslat.heldOut.momentArmRms, 0.489, 0.02 * 0.489);
  std::printf(
      "fit-paths defaults: held-out worst length %.3f mm (%s), moment arm %.3f mm; on the "
      "motion worst length %.3f mm (%s), moment arm %.3f mm\n",
      1e3 * w.heldOut.lengthMax, w.lengthMax.c_str(), 1e3 * w.heldOut.momentArmMax,
      1e3 * w.motion.lengthMax, w.motionLengthMax.c_str(), 1e3 * w.motion.momentArmMax);
  // Pinned (docs/fit-paths.md), ±2 %.
  EXPECT_NEAR(1e3 * w.heldOut.lengthMax, 3.972, 0.02 * 3.972);
  EXPECT_NEAR(1e3 * w.heldOut.momentArmMax, 13.289, 0.02 * 13.289);
  EXPECT_NEAR(1e3 * w.motion.lengthMax, 0.385, 0.02 * 0.385);
  EXPECT_NEAR(1e3 * w.motion.momentArmMax, 3.855, 0.02 * 3.855);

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

// Why the fit targets −dL/dq: PolynomialPathFitter's targets, OpenSim's unit-tension moment
// arms, are not the derivative of the lengths on gaslat's two-wrap path, and a polynomial (whose
// moment arms are −∂P/∂q) cannot match both: fitted to them, the lengths miss by 2 mm RMS.
TEST(PathFitting, OpenSimMomentArmsAsTargetsCostTheLengths) {
  PathFitOptions o;
  o.momentArms = MomentArmDefinition::UnitTension;
  const Fit f = fitExample(o, 14);
  const Worst w = worstOf(f);
  const FittedPath& gaslat = pathOf(f, "gaslat_r");
  std::printf(
      "fit-paths --fit-moment-arms opensim: worst held-out RMS length %.3f mm (%s), moment arm "
      "%.3f mm (%s)\n",
      1e3 * w.heldOut.lengthRms, w.lengthRms.c_str(), 1e3 * w.heldOut.momentArmRms,
      w.momentArmRms.c_str());
  // Measured 2026-12-21 (the figures before the change of target): 2.006 mm (gaslat_r), 1.553 mm
  // (glmax1_r). Pinned, ±2 %.
  EXPECT_EQ(w.lengthRms, "gaslat_r");
  EXPECT_NEAR(1e3 * w.heldOut.lengthRms, 2.006, 0.02 * 2.006);
  EXPECT_NEAR(1e3 * w.heldOut.momentArmRms, 1.553, 0.02 * 1.553);
  EXPECT_NEAR(gaslat.heldOut.momentArmRms, gaslat.heldOut.openSimMomentArmRms, 1e-15);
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

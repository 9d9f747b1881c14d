// FunctionBasedPaths on the bundled rajagopal80_fbp case (OpenSim 4.5's example3DWalking):
//  - acceptance: Moco's fitted polynomials against the same model's GeometryPaths (lengths and
//    OpenSim's unit-tension moment arms) at every frame of the example's coordinates; the worst
//    figures are printed per muscle and pinned;
//  - exact derivatives (gradient, Hessian, speed, the coupled moment arms MuscleGeometry
//    returns) against central differences at real operating points of that motion;
//  - welds freeze a polynomial's argument at the default pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/function_based_paths.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/geometry_batch.hpp"
#include "model/joint_welds.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"

namespace musco {
namespace {

const std::string kSource = MUSCO_SOURCE_DIR;
const std::string kModel = kSource + "/models/rajagopal80_fbp/subject_walk_scaled.osim";
const std::string kPaths =
    kSource + "/data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml";
const std::string kCoordinates = kSource + "/data/rajagopal80_fbp/coordinates.sto";

/// The example's model; the coordinates file has no mtp columns, so mtp_r and mtp_l are
/// welded at their default angle 0 (PinJoints: the identity transform there).
ModelSpec geometryModel() {
  ModelSpec spec = readOsim(kModel);
  weldJoints(spec, {"mtp_r", "mtp_l"});
  return spec;
}

ModelSpec functionBasedModel() {
  ModelSpec spec = readOsim(kModel);
  applyFunctionBasedPathSet(kPaths, spec);
  weldJoints(spec, {"mtp_r", "mtp_l"});
  return spec;
}

/// q and u at every `stride`-th row of the example's coordinates (unfiltered spline).
struct Frames {
  std::vector<double> time;
  Eigen::MatrixXd q, u;
};

Frames framesOf(const ModelSpec& spec, int stride) {
  const Table table = readTable(kCoordinates);
  KinematicsOptions options;
  options.allowExtraColumns = true;
  const PrescribedKinematics kin(table, spec, options);
  Frames f;
  for (size_t i = 0; i < table.time.size(); i += stride) f.time.push_back(table.time[i]);
  const int nf = static_cast<int>(f.time.size()), n = kin.numCoordinates();
  f.q.resize(nf, n);
  f.u.resize(nf, n);
  Eigen::VectorXd q, u, udot;
  for (int i = 0; i < nf; ++i) {
    kin.calc(f.time[i], q, u, udot);
    f.q.row(i) = q.transpose();
    f.u.row(i) = u.transpose();
  }
  return f;
}

bool isCouplerDependent(const ModelSpec& spec, int k) {
  return std::any_of(spec.couplers.begin(), spec.couplers.end(),
                     [&](const CouplerSpec& c) { return c.dependentCoordinate == k; });
}

/// Whether a muscle's GeometryPath has a point on a toes body (crosses the mtp joint).
bool reachesToes(const ModelSpec& spec, const MuscleSpec& m) {
  return std::any_of(m.path.points.begin(), m.path.points.end(), [&](const PathPointSpec& p) {
    return spec.bodies[p.body].name.rfind("toes", 0) == 0;
  });
}

struct Worst {
  double value = 0;
  std::string where;
  void update(double v, const std::string& at) {
    if (v > value) {
      value = v;
      where = at;
    }
  }
};

/// Per muscle, as measured here: worst |Δl| and worst |Δr| over the frames and coordinates (mm).
struct MuscleFigures {
  const char* name;
  double lengthMm, momentArmMm;
};
const MuscleFigures kMeasured[] = {
    {"addbrev_r", 0.120, 0.768},    {"addlong_r", 0.195, 0.854},    {"addmagDist_r", 0.204, 0.998},
    {"addmagIsch_r", 0.240, 0.939}, {"addmagMid_r", 0.300, 1.186},  {"addmagProx_r", 0.207, 0.623},
    {"bflh_r", 0.366, 1.511},       {"bfsh_r", 0.259, 1.056},       {"edl_r", 12.319, 0.342},
    {"ehl_r", 22.966, 0.177},       {"fdl_r", 1.944, 0.151},        {"fhl_r", 18.042, 0.224},
    {"gaslat_r", 3.287, 1.466},     {"gasmed_r", 0.059, 0.219},     {"glmax1_r", 0.729, 3.639},
    {"glmax2_r", 0.442, 1.889},     {"glmax3_r", 0.120, 1.305},     {"glmed1_r", 0.085, 1.080},
    {"glmed2_r", 0.204, 1.142},     {"glmed3_r", 0.159, 1.065},     {"glmin1_r", 0.066, 0.494},
    {"glmin2_r", 0.111, 1.038},     {"glmin3_r", 0.117, 0.763},     {"grac_r", 0.289, 1.194},
    {"iliacus_r", 0.347, 0.850},    {"perbrev_r", 0.055, 0.245},    {"perlong_r", 0.082, 0.360},
    {"piri_r", 0.170, 0.842},       {"psoas_r", 0.334, 1.075},      {"recfem_r", 0.365, 1.276},
    {"sart_r", 0.082, 0.612},       {"semimem_r", 0.262, 1.211},    {"semiten_r", 0.449, 1.644},
    {"soleus_r", 0.033, 0.243},     {"tfl_r", 0.453, 1.147},        {"tibant_r", 0.050, 0.352},
    {"tibpost_r", 0.037, 0.165},    {"vasint_r", 0.172, 1.007},     {"vaslat_r", 0.232, 1.426},
    {"vasmed_r", 0.176, 1.355},     {"addbrev_l", 0.138, 1.571},    {"addlong_l", 0.132, 0.757},
    {"addmagDist_l", 0.131, 0.791}, {"addmagIsch_l", 0.218, 0.924}, {"addmagMid_l", 0.169, 0.665},
    {"addmagProx_l", 0.197, 0.900}, {"bflh_l", 0.244, 1.021},       {"bfsh_l", 0.260, 1.244},
    {"edl_l", 12.321, 0.425},       {"ehl_l", 22.972, 0.253},       {"fdl_l", 1.949, 0.167},
    {"fhl_l", 18.049, 0.246},       {"gaslat_l", 3.778, 1.662},     {"gasmed_l", 0.062, 0.264},
    {"glmax1_l", 0.562, 2.268},     {"glmax2_l", 0.200, 1.429},     {"glmax3_l", 0.154, 1.584},
    {"glmed1_l", 0.081, 0.603},     {"glmed2_l", 0.205, 0.988},     {"glmed3_l", 0.229, 1.214},
    {"glmin1_l", 0.108, 0.665},     {"glmin2_l", 0.092, 0.617},     {"glmin3_l", 0.049, 0.841},
    {"grac_l", 0.394, 1.558},       {"iliacus_l", 0.132, 0.542},    {"perbrev_l", 0.065, 0.271},
    {"perlong_l", 0.095, 0.399},    {"piri_l", 0.159, 0.903},       {"psoas_l", 0.145, 0.561},
    {"recfem_l", 0.375, 1.506},     {"sart_l", 0.144, 0.900},       {"semimem_l", 0.271, 0.950},
    {"semiten_l", 0.304, 1.848},    {"soleus_l", 0.041, 0.291},     {"tfl_l", 0.309, 1.241},
    {"tibant_l", 0.062, 0.463},     {"tibpost_l", 0.043, 0.182},    {"vasint_l", 0.145, 1.079},
    {"vaslat_l", 0.175, 1.226},     {"vasmed_l", 0.272, 1.475},
};

TEST(FunctionBasedPath, MocoFitAgreesWithGeometryPaths) {
  const ModelSpec geometrySpec = geometryModel();
  const ModelSpec functionSpec = functionBasedModel();
  const Frames f = framesOf(geometrySpec, 1);
  const SimbodyModel model(geometrySpec);
  const MuscleGeometry geometry(geometrySpec), polynomial(functionSpec);
  ASSERT_EQ(polynomial.numMuscles(), 80);
  for (int m = 0; m < 80; ++m) ASSERT_TRUE(polynomial.isFunctionBased(m));
  const MuscleGeometryFrames g = calcMuscleGeometry(model, geometry, f.time, f.q, f.u, true);
  const MuscleGeometryFrames p = calcMuscleGeometry(model, polynomial, f.time, f.q, f.u, true);
  const int nf = static_cast<int>(f.time.size()), n = geometry.numCoordinates();

  // Lengths: the worst |Δl| over the muscles that end before the toes and over the 8 that
  // reach them (whose polynomials sit a constant offset from this model's paths), and over all
  // the worst |Δl − mean Δl| (the fit error once an offset is removed).
  Worst length, toeLength, centred, lengthRms, arm, armRms;
  int toeMuscles = 0;
  std::printf(
      "muscle: mean dl, worst |dl|, worst |dl - mean|, RMS dl, worst |dr| at coordinate, "
      "RMS dr (all mm)\n");
  for (int m = 0; m < 80; ++m) {
    const std::string& name = geometrySpec.muscles[m].name;
    const bool toes = reachesToes(geometrySpec, geometrySpec.muscles[m]);
    toeMuscles += toes ? 1 : 0;
    const Eigen::VectorXd dl = p.length.col(m) - g.length.col(m);
    const double mean = dl.mean(), worstDl = dl.cwiseAbs().maxCoeff();
    const double worstCentred = (dl.array() - mean).abs().maxCoeff();
    const double rms = std::sqrt(dl.squaredNorm() / nf);
    (toes ? toeLength : length).update(worstDl, name);
    centred.update(worstCentred, name);
    lengthRms.update(rms, name);
    Worst muscleArm;
    double armSquares = 0;
    int armColumns = 0;
    for (int k = 0; k < n; ++k) {
      if (isCouplerDependent(geometrySpec, k)) continue;  // r = Cᵀτ folds it into knee_angle
      const Eigen::VectorXd dr = p.momentArms[m].col(k) - g.momentArms[m].col(k);
      muscleArm.update(dr.cwiseAbs().maxCoeff(), geometrySpec.coordinates[k].name);
      if (g.momentArms[m].col(k).cwiseAbs().maxCoeff() > 1e-9) {  // a coordinate it crosses
        armSquares += dr.squaredNorm();
        ++armColumns;
      }
    }
    const double muscleArmRms = std::sqrt(armSquares / (armColumns * nf));
    arm.update(muscleArm.value, name + "/" + muscleArm.where);
    armRms.update(muscleArmRms, name);
    // Pinned per muscle: the printed 3 decimals, within 2 % or their rounding.
    EXPECT_STREQ(kMeasured[m].name, name.c_str());
    EXPECT_NEAR(1e3 * worstDl, kMeasured[m].lengthMm,
                std::max(0.02 * kMeasured[m].lengthMm, 0.0006))
        << name;
    EXPECT_NEAR(1e3 * muscleArm.value, kMeasured[m].momentArmMm,
                std::max(0.02 * kMeasured[m].momentArmMm, 0.0006))
        << name;
    std::printf("  %-13s %7.3f %7.3f %7.3f %7.3f %7.3f %-16s %6.3f%s\n", name.c_str(), 1e3 * mean,
                1e3 * worstDl, 1e3 * worstCentred, 1e3 * rms, 1e3 * muscleArm.value,
                muscleArm.where.c_str(), 1e3 * muscleArmRms, toes ? "  (reaches the toes)" : "");
  }
  std::printf(
      "over %d frames, Moco's FunctionBasedPaths against the GeometryPaths:\n"
      "  length: worst %.3f mm (%s) over the %d muscles that stop before the toes, "
      "%.3f mm (%s) over the %d that reach them; worst after removing each muscle's "
      "mean offset %.3f mm (%s); worst RMS %.3f mm (%s)\n"
      "  moment arms: worst %.3f mm (%s), worst RMS over the coordinates crossed %.3f mm "
      "(%s)\n",
      nf, 1e3 * length.value, length.where.c_str(), 80 - toeMuscles, 1e3 * toeLength.value,
      toeLength.where.c_str(), toeMuscles, 1e3 * centred.value, centred.where.c_str(),
      1e3 * lengthRms.value, lengthRms.where.c_str(), 1e3 * arm.value, arm.where.c_str(),
      1e3 * armRms.value, armRms.where.c_str());
  EXPECT_EQ(toeMuscles, 8);
  // OpenSim's unit-tension rule on two-wrap paths (stale tangent points, path_geometry.hpp)
  // gives gaslat moment arms about the pelvis rotations, which move the whole model rigidly
  // and should have none; the polynomials have none.
  Worst pelvis;
  for (int m = 0; m < 80; ++m)
    for (int k = 0; k < n; ++k) {
      const CoordinateSpec& c = geometrySpec.coordinates[k];
      if (c.name.rfind("pelvis_", 0) != 0 || c.motionType != CoordinateSpec::MotionType::Rotational)
        continue;
      pelvis.update(g.momentArms[m].col(k).cwiseAbs().maxCoeff(),
                    geometrySpec.muscles[m].name + "/" + c.name);
      EXPECT_EQ(p.momentArms[m].col(k).cwiseAbs().maxCoeff(), 0.0);
    }
  std::printf("  GeometryPath moment arms about the pelvis rotations: up to %.3f mm (%s)\n",
              1e3 * pelvis.value, pelvis.where.c_str());
  // Pinned to the figures measured here (README), within ±2 %: a change either way shows.
  const auto expectPinned = [](const Worst& w, double figureMm, const char* what) {
    EXPECT_NEAR(1e3 * w.value, figureMm, 0.02 * figureMm) << what << " (" << w.where << ")";
  };
  expectPinned(length, 3.778, "worst length error, muscles before the toes");
  expectPinned(toeLength, 22.972, "worst length error, muscles reaching the toes");
  expectPinned(centred, 3.847, "worst length error after removing the mean offset");
  expectPinned(arm, 3.639, "worst moment-arm error");
  expectPinned(armRms, 1.526, "worst moment-arm RMS");
  expectPinned(pelvis, 0.471, "GeometryPath moment arm about a pelvis rotation");
}

TEST(FunctionBasedPath, DerivativesMatchCentralDifferencesOnTheMotion) {
  const ModelSpec spec = functionBasedModel();
  const Frames f = framesOf(spec, 150);  // 9 states across the stride
  const SimbodyModel model(spec);
  const MuscleGeometry geometry(spec);
  SimbodyModel::Workspace sws = model.makeWorkspace();
  MuscleGeometry::Workspace gws = geometry.makeWorkspace();
  const int n = geometry.numCoordinates(), nm = geometry.numMuscles();
  const double h = 1e-5;
  double worstGradient = 0, worstHessian = 0, worstSpeed = 0, worstArm = 0;
  Eigen::VectorXd lengths(nm), speeds(nm), lp(nm), lm(nm), sp(nm), g(n), gp(n), gm(n);
  Eigen::MatrixXd arms, H(n, n);
  for (Eigen::Index s = 0; s < f.q.rows(); ++s) {
    const Eigen::VectorXd q = f.q.row(s).transpose(), u = f.u.row(s).transpose();
    model.setState(sws, f.time[s], q, u);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, &arms);
    const Eigen::MatrixXd C = model.kinematics(sws).coordinateCoupling();
    // Moment arms through the model: r_k = −dl/dε along the coupling vector C_k (the couplers
    // followed), and l̇ along u.
    for (int k = 0; k < n; ++k) {
      if (C.col(k).isZero()) continue;
      model.setState(sws, f.time[s], q + h * C.col(k), u);
      geometry.calcFrame(model.kinematics(sws), gws, lp, sp, nullptr);
      model.setState(sws, f.time[s], q - h * C.col(k), u);
      geometry.calcFrame(model.kinematics(sws), gws, lm, sp, nullptr);
      for (int m = 0; m < nm; ++m)
        worstArm = std::max(worstArm, std::abs(arms(k, m) + (lp[m] - lm[m]) / (2 * h)));
    }
    model.setState(sws, f.time[s], q + h * u, u);
    geometry.calcFrame(model.kinematics(sws), gws, lp, sp, nullptr);
    model.setState(sws, f.time[s], q - h * u, u);
    geometry.calcFrame(model.kinematics(sws), gws, lm, sp, nullptr);
    for (int m = 0; m < nm; ++m)
      worstSpeed = std::max(worstSpeed, std::abs(speeds[m] - (lp[m] - lm[m]) / (2 * h)));
    // Gradient and Hessian of each polynomial path in coordinate space.
    for (int m = 0; m < nm; ++m) {
      const FunctionBasedPath& path = geometry.functionPath(m);
      EXPECT_NEAR(path.calcLengthHessian(q, g, H), lengths[m], 1e-15);
      for (int k = 0; k < n; ++k) {
        Eigen::VectorXd qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        worstGradient = std::max(
            worstGradient, std::abs(g[k] - (path.calcLength(qp) - path.calcLength(qm)) / (2 * h)));
        path.calcLengthGradient(qp, gp);
        path.calcLengthGradient(qm, gm);
        worstHessian =
            std::max(worstHessian, ((gp - gm) / (2 * h) - H.col(k)).cwiseAbs().maxCoeff());
      }
      EXPECT_TRUE(H.isApprox(H.transpose(), 0.0)) << path.name();
    }
  }
  std::printf(
      "against central differences (h = 1e-5) at %d states of the motion: gradient "
      "%.2e, Hessian %.2e, speed %.2e m/s, moment arms %.2e m\n",
      static_cast<int>(f.q.rows()), worstGradient, worstHessian, worstSpeed, worstArm);
  EXPECT_LT(worstGradient, 1e-10);
  EXPECT_LT(worstHessian, 1e-10);
  EXPECT_LT(worstSpeed, 1e-9);
  EXPECT_LT(worstArm, 1e-10);
}

TEST(FunctionBasedPath, WeldFreezesAnArgumentAtTheDefaultPose) {
  const ModelSpec spec = functionBasedModel();
  ModelSpec welded = spec;
  weldJoints(welded, {"ankle_r"});
  const auto index = [](const ModelSpec& s, const std::string& name) {
    for (size_t k = 0; k < s.coordinates.size(); ++k)
      if (s.coordinates[k].name == name) return static_cast<int>(k);
    return -1;
  };
  const int ankle = index(spec, "ankle_angle_r");
  ASSERT_GE(ankle, 0);
  ASSERT_EQ(index(welded, "ankle_angle_r"), -1);
  const Frames f = framesOf(spec, 400);
  const MuscleGeometry before(spec), after(welded);
  int frozen = 0;
  for (Eigen::Index s = 0; s < f.q.rows(); ++s) {
    Eigen::VectorXd q = f.q.row(s).transpose();
    q[ankle] = spec.coordinates[ankle].defaultValue;
    Eigen::VectorXd qw(welded.coordinates.size());
    for (size_t k = 0; k < welded.coordinates.size(); ++k)
      qw[k] = q[index(spec, welded.coordinates[k].name)];
    for (int m = 0; m < before.numMuscles(); ++m)
      EXPECT_EQ(before.functionPath(m).calcLength(q), after.functionPath(m).calcLength(qw))
          << spec.muscles[m].name;
  }
  for (const MuscleSpec& m : welded.muscles)
    for (int c : m.functionBasedPath->coordinates) frozen += c < 0 ? 1 : 0;
  EXPECT_EQ(frozen, 11);  // the 11 right-leg muscles with ankle_angle_r among their arguments
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// A file's own moment_arm_functions and lengthening_speed_function replace the derivatives of
// length_function, as in OpenSim: soleus_r (a polynomial of ankle_angle_r alone) given
// R(x) = 0.04 − 0.01 x and S(x, ẋ) = 0.3 ẋ.
TEST(FunctionBasedPath, MomentArmAndSpeedFunctionsFromTheFile) {
  ModelSpec spec = functionBasedModel();
  int soleus = 0;
  while (spec.muscles[soleus].name != "soleus_r") ++soleus;
  FunctionBasedPathSpec& f = *spec.muscles[soleus].functionBasedPath;
  ASSERT_EQ(f.length.dimension, 1);
  f.momentArms = {MultivariatePolynomialSpec{1, 1, {0.04, -0.01}}};
  f.lengtheningSpeed = MultivariatePolynomialSpec{2, 1, {0.0, 0.3, 0.0}};  // 1, ẋ, x
  const int ankle = f.coordinates[0];
  const Frames frames = framesOf(spec, 300);
  const SimbodyModel model(spec);
  const MuscleGeometry geometry(spec);
  SimbodyModel::Workspace sws = model.makeWorkspace();
  MuscleGeometry::Workspace gws = geometry.makeWorkspace();
  Eigen::VectorXd lengths(80), speeds(80);
  Eigen::MatrixXd arms;
  for (Eigen::Index s = 0; s < frames.q.rows(); ++s) {
    const Eigen::VectorXd q = frames.q.row(s).transpose(), u = frames.u.row(s).transpose();
    model.setState(sws, frames.time[s], q, u);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, &arms);
    EXPECT_DOUBLE_EQ(arms(ankle, soleus), 0.04 - 0.01 * q[ankle]);
    EXPECT_DOUBLE_EQ(speeds[soleus], 0.3 * u[ankle]);
    EXPECT_EQ(lengths[soleus], geometry.functionPath(soleus).calcLength(q));  // still P
  }
  // Without a speed function the speed is −Σ r_i ẋ_i with the file's moment arms.
  f.lengtheningSpeed.reset();
  const MuscleGeometry armsOnly(spec);
  MuscleGeometry::Workspace aws = armsOnly.makeWorkspace();
  const Eigen::VectorXd q = frames.q.row(1).transpose(), u = frames.u.row(1).transpose();
  model.setState(sws, frames.time[1], q, u);
  armsOnly.calcFrame(model.kinematics(sws), aws, lengths, speeds, nullptr);
  EXPECT_DOUBLE_EQ(speeds[soleus], -(0.04 - 0.01 * q[ankle]) * u[ankle]);
}

}  // namespace
}  // namespace musco

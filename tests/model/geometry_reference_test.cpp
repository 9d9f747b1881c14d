// Acceptance: muscle-tendon lengths and moment arms against OpenSim's references, and moment
// arms against central differences of the length on the real models (wrap transitions and
// conditional-point switches included). Every comparison prints the largest difference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/geometry_batch.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"

namespace musco {
namespace {

const std::string kSource = MUSCO_SOURCE_DIR;

struct Case {
  ModelSpec spec;
  Table coordinates;
  std::vector<double> time;
  Eigen::MatrixXd q, u;
};

Case load(const std::string& model, const std::string& kinematics) {
  Case c;
  c.spec = readOsim(kSource + "/" + model);
  c.coordinates = readTable(kSource + "/" + kinematics);
  KinematicsOptions options;
  options.allowExtraColumns = true;
  const PrescribedKinematics kin(c.coordinates, c.spec, options);
  const int n = kin.numCoordinates();
  c.time = c.coordinates.time;
  c.q.resize(c.time.size(), n);
  c.u.resize(c.time.size(), n);
  Eigen::VectorXd q, u, udot;
  for (size_t i = 0; i < c.time.size(); ++i) {
    kin.calc(c.time[i], q, u, udot);
    c.q.row(i) = q.transpose();
    c.u.row(i) = u.transpose();
  }
  return c;
}

bool multiWrap(const MuscleSpec& m) { return m.path.wraps.size() >= 2; }

// max |ours − reference| over the muscles of a lengths table with (multi) or without two or more
// PathWraps, every frame.
double compareLengths(const Case& c, const MuscleGeometryFrames& g, const Table& ref,
                      std::string& where, bool multi) {
  double worst = 0;
  for (size_t m = 0; m < c.spec.muscles.size(); ++m) {
    if (multiWrap(c.spec.muscles[m]) != multi) continue;
    const Eigen::Index col = ref.columnIndex("/forceset/" + c.spec.muscles[m].name + "|length");
    EXPECT_EQ(ref.numRows(), static_cast<Eigen::Index>(c.time.size()));
    for (Eigen::Index i = 0; i < ref.numRows(); ++i) {
      EXPECT_NEAR(ref.time[i], c.time[i], 1e-6);
      const double d = std::abs(g.length(i, m) - ref.data(i, col));
      if (!(d <= worst)) {
        worst = d;
        where = c.spec.muscles[m].name + " at t = " + std::to_string(ref.time[i]);
      }
    }
  }
  return worst;
}

TEST(GeometryReference, Gait1018LengthsMatchOpenSim) {
  const Case c =
      load("data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_subject01.osim",
           "data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_state_reference.mot");
  const SimbodyModel model(c.spec);
  const MuscleGeometry geometry(c.spec);
  ASSERT_EQ(geometry.numMuscles(), 18);
  const MuscleGeometryFrames g = calcMuscleGeometry(model, geometry, c.time, c.q, c.u, false);
  const Table ref = readTable(kSource +
                              "/data/gait10dof18musc/reference/muscle_lengths/"
                              "std_testGeometryPathWrapping_walk_gait1018_muscle_lengths.sto");
  std::string where;
  const double worst = compareLengths(c, g, ref, where, false);
  std::printf("gait10dof18musc: max |lMT - OpenSim| = %.3e m (%s), %zu frames x 18 muscles\n",
              worst, where.c_str(), c.time.size());
  EXPECT_LT(worst, 1e-6);
}

TEST(GeometryReference, Rajagopal18LengthsMatchOpenSim) {
  const Case c = load("models/rajagopal18/subject_walk_armless_18musc.osim",
                      "data/rajagopal18/subject_walk_armless_coordinates.mot");
  const SimbodyModel model(c.spec);
  const MuscleGeometry geometry(c.spec);
  const MuscleGeometryFrames g = calcMuscleGeometry(model, geometry, c.time, c.q, c.u, false);
  const Table ref =
      readTable(kSource +
                "/data/rajagopal18/reference/"
                "std_testGeometryPathWrapping_subject_walk_armless_muscle_lengths.sto");
  std::string where;
  const double worst = compareLengths(c, g, ref, where, false);
  std::printf("rajagopal18: max |lMT - OpenSim| = %.3e m (%s), %zu frames, paths with < 2 wraps\n",
              worst, where.c_str(), c.time.size());
  EXPECT_LT(worst, 1e-6);
  // med_gas_r/l: a condyle and a GasMed cylinder; where both engage, OpenSim's length mixes the
  // last pass's arcs with the first pass's tangent-point positions (path_geometry.hpp).
  std::string whereMulti;
  const double worstMulti = compareLengths(c, g, ref, whereMulti, true);
  std::printf("rajagopal18: max |lMT - OpenSim| = %.3e m (%s), paths with 2 wraps\n", worstMulti,
              whereMulti.c_str());
  EXPECT_LT(worstMulti, 1e-6);
}

TEST(GeometryReference, Rajagopal18MomentArmsMatchOpenSim) {
  const Case c = load("models/rajagopal18/subject_walk_armless_18musc.osim",
                      "data/rajagopal18/subject_walk_armless_coordinates.mot");
  const SimbodyModel model(c.spec);
  const MuscleGeometry geometry(c.spec);
  const Table ref = readTable(kSource + "/data/rajagopal18/reference/opensim_moment_arms.sto");
  // Our frames at the reference times (a subset of the coordinate rows).
  std::vector<double> time;
  std::vector<int> rows;
  for (double t : ref.time) {
    int best = 0;
    for (size_t i = 0; i < c.time.size(); ++i)
      if (std::abs(c.time[i] - t) < std::abs(c.time[best] - t)) best = static_cast<int>(i);
    ASSERT_NEAR(c.time[best], t, 1e-9);
    rows.push_back(best);
    time.push_back(t);
  }
  Eigen::MatrixXd q(rows.size(), c.q.cols()), u(rows.size(), c.q.cols());
  for (size_t i = 0; i < rows.size(); ++i) {
    q.row(i) = c.q.row(rows[i]);
    u.row(i) = c.u.row(rows[i]);
  }
  const MuscleGeometryFrames g = calcMuscleGeometry(model, geometry, time, q, u, true);
  // [0]: paths with < 2 wraps, [1]: with 2 (med_gas_*: OpenSim's directions there come from
  // stale tangent-point positions, which gives them hip and pelvis moment arms).
  double worst[2] = {0, 0};
  std::string where[2];
  int compared = 0;
  for (int m = 0; m < geometry.numMuscles(); ++m)
    for (size_t k = 0; k < c.spec.coordinates.size(); ++k) {
      const auto col = ref.findColumn("/forceset/" + c.spec.muscles[m].name + "|moment_arm_" +
                                      c.spec.coordinates[k].name);
      if (!col) continue;
      ++compared;
      const int multi = multiWrap(c.spec.muscles[m]) ? 1 : 0;
      for (Eigen::Index i = 0; i < ref.numRows(); ++i) {
        const double d = std::abs(g.momentArms[m](i, k) - ref.data(i, *col));
        if (!(d <= worst[multi])) {
          worst[multi] = d;
          where[multi] = c.spec.muscles[m].name + "/" + c.spec.coordinates[k].name +
                         " at t = " + std::to_string(ref.time[i]);
        }
      }
    }
  std::printf("rajagopal18: max |r - OpenSim| = %.3e m (%s), paths with < 2 wraps\n", worst[0],
              where[0].c_str());
  std::printf("rajagopal18: max |r - OpenSim| = %.3e m (%s), paths with 2 wraps\n", worst[1],
              where[1].c_str());
  std::printf("rajagopal18: %d moment-arm columns x %lld frames\n", compared,
              static_cast<long long>(ref.numRows()));
  EXPECT_EQ(compared, static_cast<int>(ref.numColumns()));
  EXPECT_LT(worst[0], 1e-6);
  EXPECT_LT(worst[1], 1e-6);
}

// r_k = −d/dε L(q + ε C_k), central differences with h = 1e-6 over every frame of a model.
void checkMomentArmsByDifferences(const Case& c, int stride, const char* label) {
  const SimbodyModel model(c.spec);
  const MuscleGeometry geometry(c.spec);
  SimbodyModel::Workspace sws = model.makeWorkspace();
  MuscleGeometry::Workspace gws = geometry.makeWorkspace();
  const int n = geometry.numCoordinates(), nm = geometry.numMuscles();
  Eigen::VectorXd lengths(nm), speeds(nm), lp(nm), lm(nm), zero = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd arms, dummy;
  // Wrapped paths: OpenSim's tangent points are planar tangents slid along generators, not
  // geodesics, so the unit-tension moment arm (which equals OpenSim's, tested above) is not
  // exactly −dL/dq there; on two-wrap paths OpenSim's L also mixes first-pass tangent-point
  // positions with last-pass arcs (path_geometry.hpp), which puts r and L̇ further (~1e-2) from
  // the derivatives of L. Measured and printed; asserted on unwrapped paths only.
  double worst = 0, worstSpeed = 0, worstWrapped = 0, worstSpeedWrapped = 0;
  std::string where;
  const double h = 1e-6;
  for (int i = 0; i < static_cast<int>(c.time.size()); i += stride) {
    const Eigen::VectorXd q = c.q.row(i).transpose(), u = c.u.row(i).transpose();
    model.setState(sws, c.time[i], q, u);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, &arms);
    const Eigen::MatrixXd C = model.kinematics(sws).coordinateCoupling();
    for (int k = 0; k < n; ++k) {
      if (C.col(k).isZero()) continue;
      Eigen::VectorXd qp = q + h * C.col(k), qm = q - h * C.col(k);
      model.setState(sws, c.time[i], qp, zero);
      geometry.calcFrame(model.kinematics(sws), gws, lp, speeds, nullptr);
      model.setState(sws, c.time[i], qm, zero);
      geometry.calcFrame(model.kinematics(sws), gws, lm, speeds, nullptr);
      for (int m = 0; m < nm; ++m) {
        const double fd = -(lp[m] - lm[m]) / (2 * h);
        const double d = std::abs(arms(k, m) - fd);
        if (!c.spec.muscles[m].path.wraps.empty()) {
          worstWrapped = std::max(worstWrapped, d);
          continue;
        }
        if (!(d <= worst)) {
          worst = d;
          where = c.spec.muscles[m].name + "/" + c.spec.coordinates[k].name +
                  " at t = " + std::to_string(c.time[i]);
        }
      }
    }
    // L̇ against the difference of L along q + ε u (u consistent with the couplers).
    model.setState(sws, c.time[i], q, u);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, nullptr);
    const Eigen::VectorXd sp = speeds;
    Eigen::VectorXd qp = q + h * u, qm = q - h * u;
    model.completeCoupledCoordinates(qp, nullptr, nullptr);
    model.completeCoupledCoordinates(qm, nullptr, nullptr);
    model.setState(sws, c.time[i], qp, zero);
    geometry.calcFrame(model.kinematics(sws), gws, lp, speeds, nullptr);
    model.setState(sws, c.time[i], qm, zero);
    geometry.calcFrame(model.kinematics(sws), gws, lm, speeds, nullptr);
    for (int m = 0; m < nm; ++m) {
      const double d = std::abs(sp[m] - (lp[m] - lm[m]) / (2 * h));
      double& w = c.spec.muscles[m].path.wraps.empty() ? worstSpeed : worstSpeedWrapped;
      w = std::max(w, d);
    }
  }
  std::printf(
      "%s: max |r - (-dL/dq by central differences)| = %.3e (%s); max |vMT - dL/dt| = %.3e m/s\n",
      label, worst, where.c_str(), worstSpeed);
  std::printf("%s wrapped paths (not asserted): max |r + dL/dq| = %.3e, max |vMT - dL/dt| = %.3e\n",
              label, worstWrapped, worstSpeedWrapped);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worstSpeed, 1e-6);
}

TEST(GeometryReference, Gait1018MomentArmsAreMinusLengthDerivative) {
  checkMomentArmsByDifferences(
      load("data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_subject01.osim",
           "data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_state_reference.mot"),
      10, "gait10dof18musc");
}

TEST(GeometryReference, Rajagopal18MomentArmsAreMinusLengthDerivative) {
  checkMomentArmsByDifferences(load("models/rajagopal18/subject_walk_armless_18musc.osim",
                                    "data/rajagopal18/subject_walk_armless_coordinates.mot"),
                               7, "rajagopal18");
}

}  // namespace
}  // namespace musco

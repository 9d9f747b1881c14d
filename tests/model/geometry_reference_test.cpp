// Acceptance: muscle-tendon lengths and moment arms against OpenSim's references, and moment
// arms against central differences of the length on the real models (wrap transitions and
// conditional-point switches included). Every comparison prints the largest difference.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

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
  // Unwrapped paths on a 3.x file: exact once the joint frames are rounded as OpenSim's
  // upgrade rounds them (1.5e-7 m at the ankle without it). README: 3e-16 m (×3 here).
  EXPECT_LT(worst, 1e-15);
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
  EXPECT_LT(worst, 1.6e-9);  // README: 5.3e-10 m (×3)
  // med_gas_r/l: a condyle and a GasMed cylinder; where both engage, OpenSim's length mixes the
  // last pass's arcs with the first pass's tangent-point positions (path_geometry.hpp).
  std::string whereMulti;
  const double worstMulti = compareLengths(c, g, ref, whereMulti, true);
  std::printf("rajagopal18: max |lMT - OpenSim| = %.3e m (%s), paths with 2 wraps\n", worstMulti,
              whereMulti.c_str());
  EXPECT_LT(worstMulti, 1.6e-9);  // README: 5.3e-10 m, two-wrap paths included (×3)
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
  EXPECT_LT(worst[0], 7e-10);  // README: 2.3e-10 m, two-wrap paths included (×3)
  EXPECT_LT(worst[1], 7e-10);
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
  // the derivatives of L. Measured and printed; asserted on unwrapped paths only (the
  // LengthDerivative definition is asserted on every path: checkLengthDerivativeMomentArms).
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

// The path's shape at a state: which points and wraps make it up (a change between two states
// is a wrap engaging or leaving, or a conditional point switching).
std::vector<int> pathSignature(const MuscleGeometry::Workspace& gws, int m) {
  std::vector<int> sig;
  for (const PathGeometry::Entry& e : gws.paths[m].path)
    sig.push_back(e.point >= 0 ? e.point : -1 - e.pathWrap);
  return sig;
}

// The states of the check: every `stride`-th frame, and for every pair of consecutive frames
// between which some path changes shape, the states just before and after the change (located
// by bisection along the straight line between the two frames' q).
std::vector<Eigen::VectorXd> statesNearSwitches(const Case& c, const SimbodyModel& model,
                                                const MuscleGeometry& geometry, int stride,
                                                int& numSwitches) {
  SimbodyModel::Workspace sws = model.makeWorkspace();
  MuscleGeometry::Workspace gws = geometry.makeWorkspace();
  const int n = geometry.numCoordinates(), nm = geometry.numMuscles();
  Eigen::VectorXd lengths(nm), speeds(nm), zero = Eigen::VectorXd::Zero(n);
  auto signatures = [&](const Eigen::VectorXd& q) {
    model.setState(sws, 0.0, q, zero);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, nullptr);
    std::vector<std::vector<int>> sig;
    for (int m = 0; m < nm; ++m) sig.push_back(pathSignature(gws, m));
    return sig;
  };
  std::vector<Eigen::VectorXd> states;
  numSwitches = 0;
  for (int i = 0; i < static_cast<int>(c.time.size()); ++i) {
    if (i % stride == 0) states.push_back(c.q.row(i).transpose());
    if (i + 1 == static_cast<int>(c.time.size())) continue;
    const Eigen::VectorXd q0 = c.q.row(i).transpose(), q1 = c.q.row(i + 1).transpose();
    const auto s0 = signatures(q0), s1 = signatures(q1);
    for (int m = 0; m < nm; ++m) {
      if (s0[m] == s1[m]) continue;
      ++numSwitches;
      double lo = 0, hi = 1;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        const Eigen::VectorXd q = q0 + mid * (q1 - q0);
        model.setState(sws, 0.0, q, zero);
        geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, nullptr);
        (pathSignature(gws, m) == s0[m] ? lo : hi) = mid;
      }
      for (double offset : {1e-3, 1e-2}) {
        states.push_back(q0 + std::max(0.0, lo - offset) * (q1 - q0));
        states.push_back(q0 + std::min(1.0, hi + offset) * (q1 - q0));
      }
    }
  }
  return states;
}

// An exact dL/dε against differences of L(q + ε δ) at ε = 0, ±h (and ±h/2 from `halfSteps`,
// evaluated only when needed). `error` is |exact − central difference|, unless that is ≥ 1e-6
// and L switches within ±h: a kink (both one-sided differences consistent at h and h/2 but
// apart by > 1e-5) or a jump (one side inconsistent). Such a comparison is `atSwitch` only if
// `exact` agrees with a consistent side's second-order one-sided difference to 1e-6; `note`
// describes every comparison that missed the central difference.
struct DifferenceCheck {
  double error = 0;
  bool atSwitch = false;
  std::string note;
};
DifferenceCheck checkAgainstDifferences(double exact, double L0, double Lp, double Lm,
                                        const std::function<Eigen::Vector2d()>& halfSteps,
                                        double h) {
  DifferenceCheck check;
  const double central = (Lp - Lm) / (2 * h);
  check.error = std::abs(exact - central);
  if (check.error < 1e-6) return check;
  const Eigen::Vector2d half = halfSteps();  // L(q + h/2 δ), L(q − h/2 δ)
  const double fwd1 = (Lp - L0) / h, fwd2 = (half[0] - L0) / (0.5 * h);
  const double bwd1 = (L0 - Lm) / h, bwd2 = (L0 - half[1]) / (0.5 * h);
  const bool fwdOk = std::abs(fwd1 - fwd2) < 1e-5, bwdOk = std::abs(bwd1 - bwd2) < 1e-5;
  const double fwd = (-3 * L0 + 4 * half[0] - Lp) / h;
  const double bwd = (3 * L0 - 4 * half[1] + Lm) / h;
  const bool isSwitch = (fwdOk && bwdOk && std::abs(fwd - bwd) > 1e-5) || (fwdOk != bwdOk);
  const double side =
      std::min(fwdOk ? std::abs(exact - fwd) : INFINITY, bwdOk ? std::abs(exact - bwd) : INFINITY);
  check.atSwitch = isSwitch && side < 1e-6;
  char text[256];
  std::snprintf(text, sizeof text,
                "dL/de central %.6e, one-sided %.6e (%s) / %.6e (%s), exact %.6e: %s", central, fwd,
                fwdOk ? "consistent" : "jump", bwd, bwdOk ? "consistent" : "jump", exact,
                check.atSwitch ? "L switches within h (counted)" : "FAIL");
  check.note = text;
  return check;
}

// r_k = −dL/dε along C_k by the LengthDerivative definition against central differences of L
// (h = 1e-6) on every path, at the states of statesNearSwitches; and the exact L̇ against the
// difference of L along u. A state at which OpenSim's L itself switches within ±h (a kink: both
// one-sided differences consistent at h and h/2 but apart by > 1e-5; or a jump: one side
// inconsistent) has no meaningful central difference: it is counted and printed, and accepted
// only if r agrees with a consistent one-sided difference (second order).
// README: within 1e-9 m of central differences on every path, with `switchComparisons`
// comparisons exempt where OpenSim's lMT itself jumps within the step (none on either model's
// states now; two of med_gas_l once were); the length-derivative and OpenSim definitions differ on
// wrapped paths by up to `vsOpenSim` (rajagopal18: 1.8e-2 m, med_gas; < 0: not pinned).
void checkLengthDerivativeMomentArms(const Case& c, int stride, const char* label,
                                     int switchComparisons, double vsOpenSim) {
  const SimbodyModel model(c.spec);
  const MuscleGeometry geometry(c.spec, MomentArmDefinition::LengthDerivative);
  const MuscleGeometry opensim(c.spec, MomentArmDefinition::UnitTension);
  ASSERT_EQ(geometry.momentArmDefinition(), MomentArmDefinition::LengthDerivative);
  int numSwitches = 0;
  const std::vector<Eigen::VectorXd> states =
      statesNearSwitches(c, model, geometry, stride, numSwitches);
  SimbodyModel::Workspace sws = model.makeWorkspace();
  MuscleGeometry::Workspace gws = geometry.makeWorkspace();
  const int n = geometry.numCoordinates(), nm = geometry.numMuscles();
  Eigen::VectorXd lengths(nm), speeds(nm), zero = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd arms, armsOpenSim;
  MuscleGeometry::Workspace ows = opensim.makeWorkspace();
  const double h = 1e-6;
  auto lengthsAt = [&](const Eigen::VectorXd& q) {
    model.setState(sws, 0.0, q, zero);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, nullptr);
    return Eigen::VectorXd(lengths);
  };
  double worst = 0, worstWrapped = 0, worstRate = 0, worstVsOpenSim = 0;
  std::string where, whereWrapped, whereVsOpenSim;
  int compared = 0, switchStates = 0;
  for (size_t s = 0; s < states.size(); ++s) {
    const Eigen::VectorXd& q = states[s];
    model.setState(sws, 0.0, q, zero);
    geometry.calcFrame(model.kinematics(sws), gws, lengths, speeds, &arms);
    const Eigen::MatrixXd C = model.kinematics(sws).coordinateCoupling();
    opensim.calcFrame(model.kinematics(sws), ows, lengths, speeds, &armsOpenSim);
    const Eigen::VectorXd L0 = lengthsAt(q);
    for (int k = 0; k < n; ++k) {
      if (C.col(k).isZero()) continue;
      const Eigen::VectorXd Lp = lengthsAt(q + h * C.col(k)), Lm = lengthsAt(q - h * C.col(k));
      Eigen::VectorXd Lp2, Lm2;  // at ±h/2, only where needed
      for (int m = 0; m < nm; ++m) {
        ++compared;
        const bool wrapped = !c.spec.muscles[m].path.wraps.empty();
        if (wrapped) {
          const double dv = std::abs(arms(k, m) - armsOpenSim(k, m));
          if (!(dv <= worstVsOpenSim)) {
            worstVsOpenSim = dv;
            whereVsOpenSim = c.spec.muscles[m].name + "/" + c.spec.coordinates[k].name;
          }
        }
        const DifferenceCheck check = checkAgainstDifferences(
            -arms(k, m), L0[m], Lp[m], Lm[m],
            [&] {
              if (Lp2.size() == 0) {
                Lp2 = lengthsAt(q + 0.5 * h * C.col(k));
                Lm2 = lengthsAt(q - 0.5 * h * C.col(k));
              }
              return Eigen::Vector2d(Lp2[m], Lm2[m]);
            },
            h);
        if (!check.note.empty())
          std::printf("%s: %s/%s at state %zu: %s\n", label, c.spec.muscles[m].name.c_str(),
                      c.spec.coordinates[k].name.c_str(), s, check.note.c_str());
        if (check.atSwitch) {
          ++switchStates;
          continue;
        }
        const double d = check.error;
        double& w = wrapped ? worstWrapped : worst;
        if (!(d <= w)) {
          w = d;
          (wrapped ? whereWrapped : where) = c.spec.muscles[m].name + "/" +
                                             c.spec.coordinates[k].name + " at state " +
                                             std::to_string(s);
        }
      }
    }
    // The exact L̇ along a speed u with every coordinate moving (and the couplers followed).
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    for (int k = 0; k < n; ++k)
      if (!C.col(k).isZero()) u += (0.1 + 0.01 * k) * C.col(k);
    const Eigen::VectorXd Lp = lengthsAt(q + h * u), Lm = lengthsAt(q - h * u);
    Eigen::VectorXd Lp2, Lm2;
    model.setState(sws, 0.0, q, u);
    for (int m = 0; m < nm; ++m) {
      const double rate = geometry.path(m).calcLengthRate(model.kinematics(sws), gws.paths[m]);
      const DifferenceCheck check = checkAgainstDifferences(
          rate, L0[m], Lp[m], Lm[m],
          [&] {
            if (Lp2.size() == 0) {
              Lp2 = lengthsAt(q + 0.5 * h * u);
              Lm2 = lengthsAt(q - 0.5 * h * u);
              model.setState(sws, 0.0, q, u);
            }
            return Eigen::Vector2d(Lp2[m], Lm2[m]);
          },
          h);
      if (!check.note.empty())
        std::printf("%s: %s dL/dt at state %zu: %s\n", label, c.spec.muscles[m].name.c_str(), s,
                    check.note.c_str());
      if (check.atSwitch)
        ++switchStates;
      else if (!(check.error <= worstRate))
        worstRate = check.error;
    }
  }
  std::printf(
      "%s (length-derivative moment arms): %zu states (%d path switches between frames), %d "
      "comparisons: max |r + dL/dq by central differences| = %.3e (unwrapped paths, %s), %.3e "
      "(wrapped paths, %s); max |dL/dt exact - central| = %.3e m/s; %d comparisons at a switch "
      "of L within h\n",
      label, states.size(), numSwitches, compared, worst, where.c_str(), worstWrapped,
      whereWrapped.c_str(), worstRate, switchStates);
  std::printf(
      "%s: max |r_length-derivative - r_unit-tension (OpenSim)| on wrapped paths = %.3e m "
      "(%s)\n",
      label, worstVsOpenSim, whereVsOpenSim.c_str());
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worstWrapped, 1e-9);
  EXPECT_LT(worstRate, 1e-6);
  EXPECT_EQ(switchStates, switchComparisons);
  if (vsOpenSim > 0) EXPECT_NEAR(worstVsOpenSim, vsOpenSim, 0.05 * vsOpenSim);
}

TEST(GeometryReference, Gait1018LengthDerivativeMomentArmsMatchCentralDifferences) {
  checkLengthDerivativeMomentArms(
      load("data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_subject01.osim",
           "data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_state_reference.mot"),
      10, "gait10dof18musc", 0, -1);
}

TEST(GeometryReference, Rajagopal18LengthDerivativeMomentArmsMatchCentralDifferences) {
  checkLengthDerivativeMomentArms(load("models/rajagopal18/subject_walk_armless_18musc.osim",
                                       "data/rajagopal18/subject_walk_armless_coordinates.mot"),
                                  7, "rajagopal18", 0, 1.8e-2);
}

// Time per frame of the two definitions (lengths, speeds and moment arms of every muscle).
TEST(GeometryReference, Rajagopal18MomentArmDefinitionTimes) {
  const Case c = load("models/rajagopal18/subject_walk_armless_18musc.osim",
                      "data/rajagopal18/subject_walk_armless_coordinates.mot");
  const SimbodyModel model(c.spec);
  double seconds[2] = {0, 0};
  MuscleGeometryFrames g[2];
  const MomentArmDefinition definitions[2] = {MomentArmDefinition::UnitTension,
                                              MomentArmDefinition::LengthDerivative};
  for (int d = 0; d < 2; ++d) {
    const MuscleGeometry geometry(c.spec, definitions[d]);
    const auto start = std::chrono::steady_clock::now();
    g[d] = calcMuscleGeometry(model, geometry, c.time, c.q, c.u, true);
    seconds[d] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const double nf = static_cast<double>(c.time.size());
  std::printf(
      "rajagopal18 (%zu frames, 18 muscles): %.1f us/frame unit-tension, %.1f us/frame "
      "length-derivative moment arms\n",
      c.time.size(), 1e6 * seconds[0] / nf, 1e6 * seconds[1] / nf);
  // Same lengths and speeds; the moment arms agree on unwrapped paths.
  EXPECT_EQ((g[0].length - g[1].length).cwiseAbs().maxCoeff(), 0.0);
  double unwrapped = 0;
  for (size_t m = 0; m < c.spec.muscles.size(); ++m)
    if (c.spec.muscles[m].path.wraps.empty())
      unwrapped =
          std::max(unwrapped, (g[0].momentArms[m] - g[1].momentArms[m]).cwiseAbs().maxCoeff());
  std::printf("rajagopal18: max |r_length-derivative - r_unit-tension| on unwrapped paths = %.3e\n",
              unwrapped);
  EXPECT_LT(unwrapped, 1e-9);
}

}  // namespace
}  // namespace musco

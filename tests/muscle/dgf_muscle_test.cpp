// DeGrooteFregly2016Muscle at a grid point: the residual against the documented formula, its
// exact gradient and Hessian against finite differences, the equilibrium solve, the rigid
// tendon coefficients, explicit tendon dynamics and the reported outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/error.hpp"
#include "dgf_finite_difference.hpp"
#include "muscle/degroote_fregly_muscle.hpp"

namespace musco {
namespace {

std::vector<DeGrooteFregly2016Parameters> parameterSets() {
  DeGrooteFregly2016Parameters p0;  // defaults, unpennated, undamped
  p0.name = "plain";
  DeGrooteFregly2016Parameters p1;
  p1.name = "pennated_damped";
  p1.maxIsometricForce = 3500;
  p1.optimalFiberLength = 0.05;
  p1.tendonSlackLength = 0.25;
  p1.pennationAngleAtOptimal = 0.3;
  p1.fiberDamping = 0.1;
  p1.tendonStrainAtOneNormForce = 0.06;
  p1.passiveFiberStrainAtOneNormForce = 0.7;
  DeGrooteFregly2016Parameters p2;
  p2.name = "wide_no_passive";
  p2.maxIsometricForce = 800;
  p2.optimalFiberLength = 0.12;
  p2.tendonSlackLength = 0.15;
  p2.pennationAngleAtOptimal = 0.2;
  p2.maxContractionVelocity = 8;
  p2.activeForceWidthScale = 1.5;
  p2.ignorePassiveFiberForce = true;
  p2.fiberDamping = 0.05;
  return {p0, p1, p2};
}

double fiberWidth(const DeGrooteFregly2016Parameters& p) {
  return p.optimalFiberLength * std::sin(p.pennationAngleAtOptimal);
}

// lMT that puts the fiber at l̃M when the tendon carries x.
double lmtFor(const DeGrooteFregly2016Muscle& m, double normFiberLength, double x) {
  const auto& p = m.getParameters();
  const double lM = normFiberLength * p.optimalFiberLength, w = fiberWidth(p);
  return p.tendonSlackLength * m.getTendonForceLengthCurve().inverse(x) +
         std::sqrt(lM * lM - w * w);
}

// The residual written straight from muscle-model.md, for an independent check.
double documentedResidual(const DeGrooteFregly2016Muscle& m, double lMT, double vMT, double a,
                          double x, double zeta) {
  const auto& p = m.getParameters();
  const dgf::TendonForceLengthCurve& fT = m.getTendonForceLengthCurve();
  const double lTn = std::log((x + 0.2) / 0.2) / fT.getStiffness() + 1.0;
  const double lT = p.tendonSlackLength * lTn;
  const double w = fiberWidth(p);
  const double lM = std::sqrt((lMT - lT) * (lMT - lT) + w * w);
  const double cosA = (lMT - lT) / lM;
  const double vT = p.tendonSlackLength * zeta /
                    (0.2 * fT.getStiffness() * std::exp(fT.getStiffness() * (lTn - 1.0)));
  const double vMn = (vMT - vT) * cosA / (p.maxContractionVelocity * p.optimalFiberLength);
  const double lMn = lM / p.optimalFiberLength;
  const double fPE =
      p.ignorePassiveFiberForce
          ? 0.0
          : (std::exp(4 * (lMn - 1) / p.passiveFiberStrainAtOneNormForce) -
             std::exp(4 * (0.2 - 1) / p.passiveFiberStrainAtOneNormForce)) /
                (std::exp(4.0) - std::exp(4 * (0.2 - 1) / p.passiveFiberStrainAtOneNormForce));
  const double fV =
      -0.3211346127989808 *
          std::log(-8.149 * vMn - 0.374 + std::sqrt(std::pow(-8.149 * vMn - 0.374, 2) + 1)) +
      0.8825327733249912;
  const double fL = m.getActiveForceLengthCurve()(lMn);
  return x - (a * fL * fV + fPE + p.fiberDamping * vMn) * cosA;
}

TEST(DgfMuscle, ResidualMatchesDocumentedFormulaAndFiniteDifferences) {
  int checked = 0;
  for (const auto& p : parameterSets()) {
    const DeGrooteFregly2016Muscle m(p);
    const double vScale = p.maxContractionVelocity * p.optimalFiberLength;
    for (double lMn : {0.6, 1.0, 1.4})
      for (double vMTn : {-0.4, 0.0, 0.3})
        for (double a : {0.05, 0.7})
          for (double x : {0.1, 0.8, 2.0})
            for (double zeta : {-3.0, 0.0, 5.0}) {
              const double lMT = lmtFor(m, lMn, 0.8), vMT = vMTn * vScale;
              const double r = m.calcEquilibriumResidual(lMT, vMT, a, x, zeta);
              EXPECT_NEAR(r, documentedResidual(m, lMT, vMT, a, x, zeta), 1e-12);
              double rv;
              Eigen::Vector3d g;
              Eigen::Matrix3d H;
              m.calcEquilibriumResidualWithPartials(lMT, vMT, a, x, zeta, rv, g, H);
              EXPECT_DOUBLE_EQ(rv, r);
              auto f = [&](const Eigen::VectorXd& z) {
                return m.calcEquilibriumResidual(lMT, vMT, z[0], z[1], z[2]);
              };
              auto grad = [&](const Eigen::VectorXd& z) {
                double v;
                Eigen::Vector3d gg;
                Eigen::Matrix3d hh;
                m.calcEquilibriumResidualWithPartials(lMT, vMT, z[0], z[1], z[2], v, gg, hh);
                return Eigen::VectorXd(gg);
              };
              const Eigen::Vector3d z(a, x, zeta);
              const Eigen::VectorXd gfd = test::centralGradient(f, z);
              const Eigen::MatrixXd hfd = test::centralJacobian(grad, z);
              for (int i = 0; i < 3; ++i) {
                EXPECT_TRUE(test::derivativeMatches(g[i], gfd[i]))
                    << p.name << " dR/dz" << i << " lMn " << lMn << " vMT " << vMT << " a " << a
                    << " x " << x << " zeta " << zeta;
                for (int j = 0; j < 3; ++j)
                  EXPECT_TRUE(test::derivativeMatches(H(i, j), hfd(i, j)))
                      << p.name << " d2R/dz" << i << "dz" << j << " lMn " << lMn << " vMT " << vMT
                      << " a " << a << " x " << x << " zeta " << zeta;
              }
              EXPECT_EQ(H(0, 0), 0.0) << "R is affine in a";
              ++checked;
            }
  }
  EXPECT_EQ(checked, 3 * 3 * 3 * 2 * 3 * 3);
}

TEST(DgfMuscle, EquilibriumSolvesTheResidualToTheBracket) {
  int solved = 0, noRoot = 0;
  for (const auto& p : parameterSets()) {
    const DeGrooteFregly2016Muscle m(p);
    const double vScale = p.maxContractionVelocity * p.optimalFiberLength;
    for (double lMn : {0.8, 1.1, 1.3})
      for (double vMTn : {-0.2, 0.0, 0.2})
        for (double a : {0.02, 0.5, 1.0}) {
          const double lMT = lmtFor(m, lMn, 0.5), vMT = vMTn * vScale;
          if (m.calcEquilibriumResidual(lMT, vMT, a, 0.0, 0.0) > 0.0) {
            // Damping pushes harder than the weakly active fiber pulls: no x ≥ 0 balances it.
            EXPECT_THROW(m.calcEquilibriumNormTendonForce(lMT, vMT, a), Error);
            ++noRoot;
            continue;
          }
          const double x = m.calcEquilibriumNormTendonForce(lMT, vMT, a);
          ++solved;
          EXPECT_GE(x, 0.0);
          EXPECT_LE(x, 5.0);
          EXPECT_LT(std::abs(m.calcEquilibriumResidual(lMT, vMT, a, x, 0.0)), 1e-9);
          // The root lies within the final bracket around x.
          const double lo = m.calcEquilibriumResidual(lMT, vMT, a, x - 1e-10, 0.0);
          const double hi = m.calcEquilibriumResidual(lMT, vMT, a, x + 1e-10, 0.0);
          EXPECT_LE(lo * hi, 0.0) << p.name << " lMn " << lMn << " a " << a;
        }
  }
  EXPECT_EQ(solved + noRoot, 81);
  EXPECT_LE(noRoot, 3);
}

TEST(DgfMuscle, EquilibriumWithoutASignChangeThrows) {
  DeGrooteFregly2016Parameters p;
  p.name = "fast";
  const DeGrooteFregly2016Muscle m(p);
  // Shortening at 3·vmax: f_V < 0, so the fiber pushes and no x ≥ 0 balances it.
  try {
    m.calcEquilibriumNormTendonForce(lmtFor(m, 1.0, 0.0), -3.0, 1.0);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("muscle 'fast': no tendon-force equilibrium on [0, 5]"),
              std::string::npos)
        << e.what();
  }
}

TEST(DgfMuscle, IsometricAtOptimalLengthGivesFmaxTimesFlTimesCos) {
  for (auto p : parameterSets()) {
    p.ignorePassiveFiberForce = true;
    const DeGrooteFregly2016Muscle m(p);
    const double fL1 = m.getActiveForceLengthCurve()(1.0);
    const double cosA = std::cos(p.pennationAngleAtOptimal);
    const double expected = p.maxIsometricForce * fL1 * cosA;
    // Rigid tendon: lMT = lTs + lopt·cos α_opt puts the fiber at l̃M = 1.
    const double lMTrigid = p.tendonSlackLength + p.optimalFiberLength * cosA;
    const RigidTendonForce F = m.calcRigidTendonForceCoefficients(lMTrigid, 0.0);
    EXPECT_NEAR(F.slope + F.offset, expected, 1e-9 * expected) << p.name;
    EXPECT_EQ(F.offset, 0.0);
    std::printf("%s: rigid tendon force at l~M = 1, a = 1: %.12g N (Fmax f_L(1) cos a = %.12g)\n",
                p.name.c_str(), F.slope + F.offset, expected);
    // Compliant tendon: at the equilibrium the tendon carries the same force.
    const double xExpected = fL1 * cosA;
    const double lMT = lmtFor(m, 1.0, xExpected);
    const double x = m.calcEquilibriumNormTendonForce(lMT, 0.0, 1.0);
    EXPECT_NEAR(m.calcTendonForce(x), expected, 1e-7 * expected) << p.name;
    const DeGrooteFregly2016Outputs o = m.calcOutputs(lMT, 0.0, 1.0, x, 0.0);
    EXPECT_NEAR(o.normFiberLength, 1.0, 1e-8);
    EXPECT_NEAR(o.pennationAngle, p.pennationAngleAtOptimal, 1e-8);
  }
}

TEST(DgfMuscle, RigidTendonCoefficientsMatchTheFiberForce) {
  for (const auto& p : parameterSets()) {
    const DeGrooteFregly2016Muscle m(p);
    const double vScale = p.maxContractionVelocity * p.optimalFiberLength;
    for (double lMn : {0.7, 1.0, 1.35})
      for (double vMTn : {-0.5, 0.0, 0.4}) {
        const double w = fiberWidth(p), lM = lMn * p.optimalFiberLength;
        const double lMT = p.tendonSlackLength + std::sqrt(lM * lM - w * w);
        const double vMT = vMTn * vScale;
        const double cosA = std::sqrt(lM * lM - w * w) / lM;
        const double vMnorm = vMT * cosA / vScale;
        const double fL = m.getActiveForceLengthCurve()(lMn);
        const double fPE = m.getPassiveForceLengthCurve()(lMn);
        const double fV = dgf::forceVelocity(vMnorm);
        const RigidTendonForce F = m.calcRigidTendonForceCoefficients(lMT, vMT);
        const double Fm = p.maxIsometricForce;
        EXPECT_NEAR(F.slope, Fm * fL * fV * cosA, 1e-10 * Fm);
        EXPECT_NEAR(F.offset, Fm * (fPE + p.fiberDamping * vMnorm) * cosA, 1e-10 * Fm);
        const DeGrooteFregly2016Outputs o = m.calcRigidTendonOutputs(lMT, vMT, 0.3);
        EXPECT_NEAR(o.tendonForce, 0.3 * F.slope + F.offset, 1e-10 * Fm);
        EXPECT_NEAR(o.normFiberLength, lMn, 1e-12);
        EXPECT_NEAR(o.normFiberVelocity, vMnorm, 1e-12);
        EXPECT_EQ(o.tendonLength, p.tendonSlackLength);
      }
  }
}

TEST(DgfMuscle, ExplicitTendonDynamicsSatisfiesTheResidual) {
  int inverse = 0, newton = 0;
  for (const auto& p : parameterSets()) {
    const DeGrooteFregly2016Muscle m(p);
    const double vScale = p.maxContractionVelocity * p.optimalFiberLength;
    for (double lMn : {0.7, 1.0, 1.3})
      for (double vMTn : {-0.3, 0.0, 0.3})
        for (double a : {0.0003, 0.2, 0.9})
          for (double x : {0.05, 0.5, 1.2}) {
            const double lMT = lmtFor(m, lMn, 0.5), vMT = vMTn * vScale;
            const ExplicitTendonDynamics d = m.calcExplicitTendonDynamics(lMT, vMT, a, x);
            if (d.velocityAtBound) continue;
            (p.fiberDamping == 0.0 && a > 0.01 ? inverse : newton)++;
            EXPECT_NEAR(m.calcEquilibriumResidual(lMT, vMT, a, x, d.normTendonForceDerivative), 0.0,
                        1e-10)
                << p.name << " lMn " << lMn << " a " << a << " x " << x;
            auto f = [&](const Eigen::VectorXd& z) {
              return m.calcExplicitTendonDynamics(lMT, vMT, z[0], z[1]).normTendonForceDerivative;
            };
            // Small steps: a may be 3e-4 and must stay positive.
            const Eigen::VectorXd gfd = test::centralGradient(f, Eigen::Vector2d(a, x), 1e-5);
            EXPECT_TRUE(test::derivativeMatches(d.partialActivation, gfd[0]))
                << p.name << " d/da lMn " << lMn << " vMT " << vMT << " a " << a << " x " << x;
            EXPECT_TRUE(test::derivativeMatches(d.partialNormTendonForce, gfd[1]))
                << p.name << " d/dx lMn " << lMn << " vMT " << vMT << " a " << a << " x " << x;
          }
  }
  std::printf("explicit tendon points checked: %d by the inverse curve, %d by Newton\n", inverse,
              newton);
  EXPECT_GT(inverse, 20);
  EXPECT_GT(newton, 20);
}

TEST(DgfMuscle, ExplicitTendonDynamicsAtZeroActivationHitsTheVelocityBound) {
  DeGrooteFregly2016Parameters p;
  p.ignorePassiveFiberForce = true;
  const DeGrooteFregly2016Muscle m(p);
  const double lMT = lmtFor(m, 1.0, 0.5);
  const ExplicitTendonDynamics d = m.calcExplicitTendonDynamics(lMT, 0.0, 0.0, 0.5);
  EXPECT_TRUE(d.velocityAtBound);
  // Tendon force with no fiber force: the fiber must lengthen as fast as allowed.
  EXPECT_EQ(d.normFiberVelocity, DeGrooteFregly2016Muscle::kExplicitVelocityBound);
  EXPECT_LT(d.normTendonForceDerivative, 0.0);
  EXPECT_EQ(d.partialActivation, 0.0);
  auto f = [&](const Eigen::VectorXd& z) {
    return m.calcExplicitTendonDynamics(lMT, 0.0, 0.0, z[0]).normTendonForceDerivative;
  };
  EXPECT_TRUE(test::derivativeMatches(
      d.partialNormTendonForce, test::centralGradient(f, Eigen::VectorXd::Constant(1, 0.5))[0]));
}

TEST(DgfMuscle, OutputsAreConsistent) {
  for (const auto& p : parameterSets()) {
    const DeGrooteFregly2016Muscle m(p);
    const double lMT = lmtFor(m, 1.1, 0.6), vMT = 0.1, a = 0.4, x = 0.7, zeta = 2.0;
    const DeGrooteFregly2016Outputs o = m.calcOutputs(lMT, vMT, a, x, zeta);
    const double w = fiberWidth(p);
    EXPECT_NEAR(o.tendonLength, p.tendonSlackLength * m.getTendonForceLengthCurve().inverse(x),
                1e-15);
    EXPECT_NEAR(o.fiberLength * o.fiberLength, std::pow(lMT - o.tendonLength, 2) + w * w, 1e-14);
    EXPECT_NEAR(o.normFiberLength, o.fiberLength / p.optimalFiberLength, 1e-14);
    EXPECT_NEAR(std::cos(o.pennationAngle), o.cosPennationAngle, 1e-14);
    EXPECT_NEAR(o.fiberVelocity, (vMT - o.tendonVelocity) * o.cosPennationAngle, 1e-14);
    EXPECT_DOUBLE_EQ(o.tendonForce, p.maxIsometricForce * x);
    EXPECT_NEAR(o.tendonForce - o.activeFiberForceAlongTendon - o.passiveFiberForceAlongTendon,
                p.maxIsometricForce * o.equilibriumResidual, 1e-9);
    EXPECT_NEAR(o.equilibriumResidual, m.calcEquilibriumResidual(lMT, vMT, a, x, zeta), 1e-15);
    if (p.ignorePassiveFiberForce) {
      EXPECT_EQ(o.passiveElasticFiberForceAlongTendon, 0.0);
    }
  }
}

TEST(DgfMuscle, RejectsInvalidParameters) {
  DeGrooteFregly2016Parameters p;
  p.name = "soleus_r";
  p.activeForceWidthScale = 0.5;
  try {
    DeGrooteFregly2016Muscle m(p);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "muscle 'soleus_r': active_force_width_scale must be >= 1 (got 0.5)");
  }
  p.activeForceWidthScale = 1.0;
  p.deactivationTimeConstant = 0.0;
  EXPECT_THROW(DeGrooteFregly2016Muscle{p}, InputError);
}

}  // namespace
}  // namespace musco

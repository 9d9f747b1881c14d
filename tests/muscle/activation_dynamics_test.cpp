// Activation dynamics (muscle-model.md §Activation dynamics): sign, the activation/deactivation
// asymmetry, per-muscle constants, and exact derivatives against finite differences.
#include "muscle/activation_dynamics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "dgf_finite_difference.hpp"
#include "muscle/degroote_fregly_muscle.hpp"

namespace musco {
namespace {

// ȧ written straight from the documented formula.
double documented(double e, double a, double tauA, double tauD, double b) {
  const double f = 0.5 * std::tanh(b * (e - a));
  const double z = 0.5 + 1.5 * a;
  return ((f + 0.5) / (tauA * z) + (0.5 - f) * z / tauD) * (e - a);
}

TEST(ActivationDynamics, MatchesTheDocumentedFormula) {
  const ActivationDynamics def;
  EXPECT_EQ(def.getActivationTimeConstant(), 0.015);
  EXPECT_EQ(def.getDeactivationTimeConstant(), 0.060);
  EXPECT_EQ(def.getSmoothing(), 0.1);
  const ActivationDynamics custom(0.01, 0.04, 10.0);
  for (double e : {0.0, 0.3, 1.0})
    for (double a : {0.01, 0.5, 0.95}) {
      EXPECT_NEAR(def.calcDerivative(e, a), documented(e, a, 0.015, 0.060, 0.1), 1e-12);
      EXPECT_NEAR(custom.calcDerivative(e, a), documented(e, a, 0.01, 0.04, 10.0), 1e-12);
    }
}

TEST(ActivationDynamics, SignFollowsExcitationMinusActivation) {
  for (double b : {0.1, 10.0}) {
    const ActivationDynamics ad(0.015, 0.060, b);
    for (double a : {0.05, 0.4, 0.8}) {
      EXPECT_GT(ad.calcDerivative(a + 0.1, a), 0.0);
      EXPECT_LT(ad.calcDerivative(a - 0.04, a), 0.0);
      EXPECT_EQ(ad.calcDerivative(a, a), 0.0);
    }
  }
}

TEST(ActivationDynamics, SmoothingTenGivesTheActivationDeactivationAsymmetry) {
  // With b = 10 the tanh switch is nearly sharp: rising uses τa·z, falling uses τd/z.
  const double a = 0.5, d = 0.3, z = 0.5 + 1.5 * a;
  const ActivationDynamics sharp(0.015, 0.060, 10.0), smooth(0.015, 0.060, 0.1);
  const double up = sharp.calcDerivative(a + d, a), down = -sharp.calcDerivative(a - d, a);
  EXPECT_NEAR(up, d / (0.015 * z), 0.01 * up);
  EXPECT_NEAR(down, d * z / 0.060, 0.01 * down);
  const double ratioSharp = up / down;
  const double ratioSmooth = smooth.calcDerivative(a + d, a) / -smooth.calcDerivative(a - d, a);
  std::printf("rise/fall rate ratio at a = 0.5, |e - a| = 0.3: b = 10: %.4g, b = 0.1: %.4g\n",
              ratioSharp, ratioSmooth);
  EXPECT_GT(ratioSharp, 2.0);
  EXPECT_LT(std::abs(ratioSmooth - 1.0), 0.1 * std::abs(ratioSharp - 1.0));
}

TEST(ActivationDynamics, EachMuscleUsesItsOwnConstants) {
  DeGrooteFregly2016Parameters p1, p2;
  p1.name = "fast";
  p1.activationTimeConstant = 0.010;
  p1.deactivationTimeConstant = 0.040;
  p1.activationDynamicsSmoothing = 10.0;
  p2.name = "slow";
  p2.activationTimeConstant = 0.030;
  p2.deactivationTimeConstant = 0.120;
  p2.activationDynamicsSmoothing = 0.1;
  const DeGrooteFregly2016Muscle m1(p1), m2(p2);
  for (double e : {0.1, 0.9}) {
    const double d1 = m1.getActivationDynamics().calcDerivative(e, 0.4);
    const double d2 = m2.getActivationDynamics().calcDerivative(e, 0.4);
    EXPECT_NEAR(d1, documented(e, 0.4, 0.010, 0.040, 10.0), 1e-12);
    EXPECT_NEAR(d2, documented(e, 0.4, 0.030, 0.120, 0.1), 1e-12);
    EXPECT_GT(std::abs(d1 - d2), 0.2 * std::abs(d1));
  }
}

TEST(ActivationDynamics, DerivativesMatchFiniteDifferences) {
  for (double b : {0.1, 10.0}) {
    const ActivationDynamics ad(0.012, 0.055, b);
    for (double e : {0.0, 0.25, 0.6, 1.0})
      for (double a : {0.01, 0.3, 0.62, 0.99}) {
        double v;
        Eigen::Vector2d g;
        Eigen::Matrix2d H;
        ad.calcDerivativeWithPartials(e, a, v, g, H);
        EXPECT_NEAR(v, ad.calcDerivative(e, a), 1e-12 * std::abs(v));
        // The hand-derived partials agree with forward-mode duals of the template.
        const Dual2<2> dual = ad.calc(Dual2<2>::variable(e, 0), Dual2<2>::variable(a, 1));
        for (int i = 0; i < 2; ++i) {
          EXPECT_NEAR(g[i], dual.g[i], 1e-12 * std::max(1.0, std::abs(g[i])));
          for (int j = 0; j < 2; ++j)
            EXPECT_NEAR(H(i, j), dual.hess(i, j), 1e-12 * std::max(1.0, std::abs(H(i, j))));
        }
        auto f = [&](const Eigen::VectorXd& z) { return ad.calcDerivative(z[0], z[1]); };
        auto grad = [&](const Eigen::VectorXd& z) {
          double vv;
          Eigen::Vector2d gg;
          Eigen::Matrix2d hh;
          ad.calcDerivativeWithPartials(z[0], z[1], vv, gg, hh);
          return Eigen::VectorXd(gg);
        };
        const Eigen::Vector2d z(e, a);
        const Eigen::VectorXd gfd = test::centralGradient(f, z);
        const Eigen::MatrixXd hfd = test::centralJacobian(grad, z);
        for (int i = 0; i < 2; ++i) {
          EXPECT_TRUE(test::derivativeMatches(g[i], gfd[i]))
              << "b " << b << " e " << e << " a " << a;
          for (int j = 0; j < 2; ++j)
            EXPECT_TRUE(test::derivativeMatches(H(i, j), hfd(i, j)))
                << "H" << i << j << " b " << b << " e " << e << " a " << a;
        }
      }
  }
}

TEST(ActivationDynamics, RejectsNonPositiveConstants) {
  try {
    ActivationDynamics(0.0, 0.06, 0.1, "tib_ant_l");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "muscle 'tib_ant_l': activation_time_constant must be > 0 (got 0)");
  }
  EXPECT_THROW(ActivationDynamics(0.01, 0.06, -1.0), InputError);
}

}  // namespace
}  // namespace musco

// DeGrooteFregly2016 curves: the published checks (../shared/docs/muscle-model.md) and every
// first and second derivative against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dgf_finite_difference.hpp"
#include "muscle/degroote_fregly_curves.hpp"

namespace musco {
namespace {

using dgf::calcCurveDerivatives;

// f'(x) and f''(x) of a curve against central differences of its value and of its exact
// first derivative.
template <class Curve>
void expectDerivativesMatch(const Curve& curve, double x, const char* name) {
  const dgf::CurvePoint c = calcCurveDerivatives(curve, x);
  EXPECT_DOUBLE_EQ(c.value, curve(x)) << name << " at " << x;
  const double h = test::fdStep(x);
  const double d1 = test::centralDifference([&](double t) { return curve(x + t); }, h);
  const double d2 = test::centralDifference(
      [&](double t) { return calcCurveDerivatives(curve, x + t).first; }, h);
  EXPECT_TRUE(test::derivativeMatches(c.first, d1)) << name << "' at " << x;
  EXPECT_TRUE(test::derivativeMatches(c.second, d2)) << name << "'' at " << x;
}

TEST(DgfCurves, ActiveForceLengthAtOptimalLength) {
  // The published constants make the three Gaussians sum to 1 at l̃M = 1 only to rounding.
  const double fL1 = dgf::ActiveForceLengthCurve{}(1.0);
  std::printf("f_L(1) = %.17g (1 - f_L(1) = %.3g)\n", fL1, 1.0 - fL1);
  EXPECT_NEAR(fL1, 1.0, 1e-12);
  // The width scale stretches the curve about l̃M = 1.
  const dgf::ActiveForceLengthCurve wide{1.5};
  EXPECT_DOUBLE_EQ(wide(1.0), fL1);
  EXPECT_NEAR(wide(1.0 + 1.5 * 0.3), dgf::ActiveForceLengthCurve{}(1.3), 1e-15);
  EXPECT_NEAR(wide(1.0 - 1.5 * 0.4), dgf::ActiveForceLengthCurve{}(0.6), 1e-15);
}

TEST(DgfCurves, ActiveForceLengthHandDerivativesEqualTheGenericDuals) {
  // Dual2<1> takes the hand-derived path; Dual2<2> the generic template.
  for (double w : {1.0, 1.7})
    for (double l : {0.3, 0.55, 0.9, 1.0, 1.25, 1.6}) {
      const dgf::ActiveForceLengthCurve fL{w};
      const Dual2<1> hand = fL(Dual2<1>::variable(l, 0));
      const Dual2<2> generic = fL(Dual2<2>::variable(l, 1));
      EXPECT_NEAR(hand.v, generic.v, 1e-15);
      EXPECT_NEAR(hand.g[0], generic.g[1], 1e-13 * std::max(1.0, std::abs(hand.g[0])));
      EXPECT_NEAR(hand.h[0], generic.hess(1, 1), 1e-12 * std::max(1.0, std::abs(hand.h[0])));
      EXPECT_EQ(generic.g[0], 0.0);
    }
}

TEST(DgfCurves, PassiveForceLengthPublishedValues) {
  const dgf::PassiveForceLengthCurve fPE(0.6, false);
  EXPECT_NEAR(fPE(1.0), 0.0182288, 5e-8);
  EXPECT_EQ(fPE(0.2), 0.0);
  EXPECT_NEAR(fPE(1.6), 1.0, 1e-15) << "one normalized force at l̃M = 1 + e0";
  for (double e0 : {0.35, 0.5, 0.7, 0.93}) {
    EXPECT_EQ(dgf::PassiveForceLengthCurve(e0, false)(0.2), 0.0) << e0;
    EXPECT_NEAR(dgf::PassiveForceLengthCurve(e0, false)(1.0 + e0), 1.0, 1e-14) << e0;
  }
  const dgf::PassiveForceLengthCurve ignored(0.6, true);
  EXPECT_EQ(ignored(1.5), 0.0);
  EXPECT_EQ(calcCurveDerivatives(ignored, 1.5).first, 0.0);
}

TEST(DgfCurves, ForceVelocityPublishedValuesAndInverse) {
  EXPECT_NEAR(dgf::forceVelocity(-1.0), 0.0, 1e-14);
  EXPECT_NEAR(dgf::forceVelocity(0.0), 1.0, 1e-14);
  EXPECT_NEAR(dgf::forceVelocity(1.0), 1.794, 5e-4);
  for (double v : {-1.0, -0.63, -0.2, 0.0, 0.1, 0.45, 1.0}) {
    EXPECT_NEAR(dgf::forceVelocityInverse(dgf::forceVelocity(v)), v, 1e-12) << v;
  }
  for (double f : {0.05, 0.5, 1.0, 1.3, 1.7}) {
    EXPECT_NEAR(dgf::forceVelocity(dgf::forceVelocityInverse(f)), f, 1e-12) << f;
  }
}

TEST(DgfCurves, TendonForceLengthPublishedValuesAndInverse) {
  const dgf::TendonForceLengthCurve fT(0.049);
  EXPECT_NEAR(fT.getStiffness(), 36.5665, 5e-5);
  EXPECT_NEAR(fT(1.0), 0.0, 1e-15);
  EXPECT_NEAR(fT(1.049), 1.0, 1e-13);
  const dgf::TendonForceLengthCurve stiff(0.033);
  EXPECT_NEAR(stiff(1.033), 1.0, 1e-13);
  for (double x : {0.0, 0.01, 0.3, 1.0, 2.5, 5.0}) {
    EXPECT_NEAR(fT(fT.inverse(x)), x, 1e-12) << x;
    EXPECT_NEAR(stiff(stiff.inverse(x)), x, 1e-12) << x;
  }
}

TEST(DgfCurves, DerivativesMatchFiniteDifferences) {
  const dgf::ActiveForceLengthCurve fL1{1.0}, fL2{1.8};
  const dgf::PassiveForceLengthCurve fPE1(0.6, false), fPE2(0.35, false);
  const dgf::TendonForceLengthCurve fT1(0.049), fT2(0.1);
  auto fV = [](const auto& v) { return dgf::forceVelocity(v); };
  auto fVinv = [](const auto& f) { return dgf::forceVelocityInverse(f); };
  for (double l : {0.25, 0.45, 0.6, 0.8, 1.0, 1.2, 1.45, 1.7}) {
    expectDerivativesMatch(fL1, l, "f_L");
    expectDerivativesMatch(fL2, l, "f_L(w=1.8)");
    expectDerivativesMatch(fPE1, l, "f_PE");
    expectDerivativesMatch(fPE2, l, "f_PE(e0=0.35)");
  }
  for (double v : {-1.0, -0.7, -0.3, -0.05, 0.0, 0.2, 0.6, 1.0})
    expectDerivativesMatch(fV, v, "f_V");
  for (double f : {0.05, 0.4, 1.0, 1.3, 1.75}) expectDerivativesMatch(fVinv, f, "f_V^-1");
  for (double l : {0.99, 1.0, 1.02, 1.05, 1.08}) {
    expectDerivativesMatch(fT1, l, "f_T");
    expectDerivativesMatch(fT2, l, "f_T(0.1)");
  }
  auto fTinv = [&](const auto& x) { return fT1.inverse(x); };
  for (double x : {0.0, 0.05, 0.5, 1.0, 3.0, 5.0}) expectDerivativesMatch(fTinv, x, "f_T^-1");
  // The closed form of the tendon stiffness the muscle relies on: df_T/dl̃T = kT·(f_T + c3).
  for (double l : {1.0, 1.03, 1.06}) {
    EXPECT_NEAR(calcCurveDerivatives(fT1, l).first, fT1.getStiffness() * (fT1(l) + 0.2), 1e-12);
  }
}

}  // namespace
}  // namespace musco

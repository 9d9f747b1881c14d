// Thelen2003's force–length and velocity law as OpenSim's static optimization uses them
// (../shared/docs/opensim-algorithms.md §5.4): derivatives against finite differences, the
// linear extensions, and the force–velocity inversion round trip.
#include "muscle/thelen_curves.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.hpp"

namespace musco {
namespace {

TEST(ThelenCurves, ActiveForceLength) {
  EXPECT_EQ(calcThelenActiveForceLength(1.0, 0.45).value, 1.0);
  EXPECT_EQ(calcThelenActiveForceLength(1.0, 0.45).slope, 0.0);
  EXPECT_NEAR(calcThelenActiveForceLength(1.3, 0.45).value, std::exp(-0.09 / 0.45), 1e-15);
  double worst = 0.0;
  for (double l = 0.3; l <= 1.8; l += 0.01) {
    const double h = 1e-6;
    const double fd = (calcThelenActiveForceLength(l + h, 0.45).value -
                       calcThelenActiveForceLength(l - h, 0.45).value) /
                      (2 * h);
    worst = std::max(worst, std::abs(fd - calcThelenActiveForceLength(l, 0.45).slope));
  }
  std::printf("Thelen f_L: worst |df/dl - finite difference| = %.3g\n", worst);
  EXPECT_LE(worst, 1e-8);
}

TEST(ThelenCurves, VelocityLawKnownPoints) {
  const ThelenForceVelocityParams p;
  for (double a : {1.0, 0.4}) {
    const double fL = 0.8, aFl = a * fL;
    // Isometric at F = a f_L; maximum shortening −(0.25 + 0.75a) at F = 0.
    EXPECT_NEAR(calcThelenNormFiberVelocity(a, fL, aFl, p).value, 0.0, 1e-15);
    EXPECT_NEAR(calcThelenNormFiberVelocity(a, fL, 0.0, p).value, -(0.25 + 0.75 * a), 1e-15);
    // Concentric slope at F = 0: k (b − (F − A) b′)/b² with b = A, b′ = 1/A_f.
    const double k = 0.25 + 0.75 * a;
    EXPECT_NEAR(calcThelenNormFiberVelocity(a, fL, 0.0, p).slope,
                k * (aFl + aFl / p.af) / (aFl * aFl), 1e-12);
  }
}

TEST(ThelenCurves, VelocityLawSlopeAndContinuity) {
  const ThelenForceVelocityParams p;
  const double a = 1.0, fL = 0.9, aFl = a * fL;
  double worst = 0.0;
  const double h = 1e-8;  // g″ jumps where the linear extensions join: O(h) error there
  for (double f = -0.3; f <= 1.6; f += 0.001) {
    if (std::abs(f - aFl) < h) continue;  // the kink below
    const double fd = (calcThelenNormFiberVelocity(a, fL, f + h, p).value -
                       calcThelenNormFiberVelocity(a, fL, f - h, p).value) /
                      (2 * h);
    const double slope = calcThelenNormFiberVelocity(a, fL, f, p).slope;
    worst = std::max(worst, std::abs(fd - slope) / std::max(1.0, std::abs(slope)));
  }
  std::printf("Thelen velocity law: worst relative |dg/dF - finite difference| = %.3g\n", worst);
  EXPECT_LE(worst, 1e-6);
  // Thelen's law has a kink at the isometric force: slope k/b with b = A(1 + 1/A_f) on the
  // concentric side and b = A(2 + 2/A_f) on the eccentric side.
  const double k = 0.25 + 0.75 * a;
  EXPECT_NEAR(calcThelenNormFiberVelocity(a, fL, aFl, p).slope, k / (aFl * (1 + 1 / p.af)), 1e-12);
  EXPECT_NEAR(calcThelenNormFiberVelocity(a, fL, aFl * (1 + 1e-12), p).slope,
              k / (aFl * (2 + 2 / p.af)), 1e-9);
  // The linear extensions join the rational branch with matching value and slope.
  for (double f0 : {0.0, 0.95 * aFl * p.flen}) {
    const ThelenValueSlope below = calcThelenNormFiberVelocity(a, fL, f0 - 1e-9, p);
    const ThelenValueSlope above = calcThelenNormFiberVelocity(a, fL, f0 + 1e-9, p);
    EXPECT_NEAR(below.value, above.value, 1e-7);
    EXPECT_NEAR(below.slope, above.slope, 1e-6 * std::abs(above.slope));
  }
  // Beyond the eccentric threshold the law is exactly linear.
  const double fE = 0.95 * aFl * p.flen;
  const ThelenValueSlope e1 = calcThelenNormFiberVelocity(a, fL, fE + 0.1, p);
  const ThelenValueSlope e2 = calcThelenNormFiberVelocity(a, fL, fE + 0.3, p);
  EXPECT_NEAR(e2.value - e1.value, 0.2 * e1.slope, 1e-14);
  EXPECT_EQ(e1.slope, e2.slope);
}

TEST(ThelenCurves, ForceVelocityInverseRoundTrip) {
  const ThelenForceVelocityParams p;
  double worst = 0.0;
  for (double a : {1.0, 0.5, 0.05}) {
    for (double fL : {1.0, 0.6, 0.2}) {
      for (double fV = 0.02; fV <= 1.5; fV += 0.02) {
        const double v = calcThelenNormFiberVelocity(a, fL, a * fL * fV, p).value;
        const double back = calcThelenForceVelocityInverse(a, fL, v, p);
        // Mean value theorem: |g(F) − ṽ| < 1e-6 gives |ΔF| < 1e-6/min g′ between the two
        // forces. g′ is monotone on each side of the kink at A, whose eccentric side has the
        // smallest slope k/(A(2 + 2/A_f)).
        const double aFl = a * fL, k = 0.25 + 0.75 * a;
        const double lo = aFl * std::min(back, fV), hi = aFl * std::max(back, fV);
        double minSlope = std::min(calcThelenNormFiberVelocity(a, fL, lo, p).slope,
                                   calcThelenNormFiberVelocity(a, fL, hi, p).slope);
        if (lo <= aFl && aFl <= hi) minSlope = std::min(minSlope, k / (aFl * (2 + 2 / p.af)));
        const double bound = 1e-6 / (minSlope * aFl);
        EXPECT_LE(std::abs(back - fV), bound) << "a " << a << " fL " << fL << " fV " << fV;
        worst = std::max(worst, std::abs(back - fV) / bound);
      }
    }
  }
  std::printf("Thelen f_V inversion round trip: worst error %.3g of the tolerance bound\n", worst);
  EXPECT_EQ(calcThelenForceVelocityInverse(1.0, 0.7, 0.0, p), 1.0);
  // Faster than the maximum shortening velocity: the force would be negative, f_V is clamped.
  EXPECT_EQ(calcThelenForceVelocityInverse(1.0, 0.7, -1.5, p), 0.0);
  EXPECT_THROW(calcThelenForceVelocityInverse(1.0, 0.7, 0.5, p, 1e-6, 0), Error);
}

}  // namespace
}  // namespace musco

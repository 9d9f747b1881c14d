// Derivatives of the Millard curves against central finite differences, over each whole curve
// including the extrapolated regions, and C² continuity at the segment joints (§2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "muscle/millard_active_force_length.hpp"
#include "muscle/millard_fiber_force_length.hpp"
#include "muscle/millard_force_velocity.hpp"
#include "muscle/millard_tendon_force_length.hpp"

namespace musco {
namespace {

std::vector<SmoothSegmentedFunction> allCurves() {
  ForceVelocityParams fvElastic;
  fvElastic.concentricSlopeAtVmax = 0.125;
  fvElastic.eccentricSlopeAtVmax = 0.075;
  ActiveForceLengthParams flZero;
  flZero.minimumValue = 0.0;
  return {makeActiveForceLengthCurve({}),
          makeActiveForceLengthCurve(flZero),
          makeForceVelocityCurve({}),
          makeForceVelocityCurve(fvElastic),
          makeForceVelocityInverseCurve(fvElastic),
          makeFiberForceLengthCurve({}),
          makeTendonForceLengthCurve({})};
}

// Step h = 1e-6 of the domain width: the Newton tolerance on x (2.2e-14) then contributes
// 2.2e-14·|f′|/h ≈ 2e-8 of the slope scale. f‴ jumps at the joints, so a central difference of
// f′ straddling a joint has an O(h) error: those stencils are skipped for the second derivative
// (JointsAreC2AndHalfOpen checks f″ there directly).
TEST(MillardCurveDerivatives, MatchFiniteDifferencesIncludingExtrapolation) {
  for (const SmoothSegmentedFunction& f : allCurves()) {
    const double width = f.getMaxX() - f.getMinX();
    const double h = 1e-6 * width;
    const int n = 2001;
    std::vector<CurvePoint> points(n);
    std::vector<double> xs(n);
    double slopeScale = 0.0, curvatureScale = 0.0;
    for (int i = 0; i < n; ++i) {
      xs[i] = f.getMinX() - 0.2 * width + 1.4 * width * i / (n - 1);
      points[i] = f.calcValueAndDerivatives(xs[i]);
      slopeScale = std::max(slopeScale, std::abs(points[i].slope));
      curvatureScale = std::max(curvatureScale, std::abs(points[i].curvature));
    }
    double worst1 = 0.0, worst2 = 0.0;
    int skipped = 0;
    for (int i = 0; i < n; ++i) {
      const double x = xs[i];
      bool straddles = false;
      for (const QuinticBezierSegment& s : f.getSegments())
        straddles = straddles || std::abs(x - s.x[0]) < h || std::abs(x - s.x[5]) < h;
      const double fd1 = (f.calcValue(x + h) - f.calcValue(x - h)) / (2 * h);
      const double fd2 = (f.calcDerivative(x + h, 1) - f.calcDerivative(x - h, 1)) / (2 * h);
      const double e1 = std::abs(fd1 - points[i].slope) / slopeScale;
      const double e2 = std::abs(fd2 - points[i].curvature) / curvatureScale;
      EXPECT_LE(e1, 1e-6) << f.getName() << " x = " << x;
      EXPECT_EQ(points[i].curvature, f.calcDerivative(x, 2));
      worst1 = std::max(worst1, e1);
      if (straddles) {
        ++skipped;
        continue;
      }
      EXPECT_LE(e2, 1e-6) << f.getName() << " x = " << x;
      worst2 = std::max(worst2, e2);
    }
    std::printf(
        "%s: worst finite-difference error, first %.3g of max|f'| = %.4g, second %.3g of "
        "max|f''| = %.4g (%d of %d stencils straddle a joint)\n",
        f.getName().c_str(), worst1, slopeScale, worst2, curvatureScale, skipped, n);
    EXPECT_LE(skipped, 2 * int(f.getSegments().size()) + 2);
  }
}

// The end points are those of the Bézier segments, so the lines continue the curve; tolerance:
// the rounding of x = x_end ± dx, 4ε|x| times the slope.
TEST(MillardCurveDerivatives, ExtrapolationIsLinear) {
  const double eps = std::numeric_limits<double>::epsilon();
  for (const SmoothSegmentedFunction& f : allCurves()) {
    EXPECT_EQ(f.calcValue(f.getMinX()), f.getSegments().front().y[0]);
    EXPECT_EQ(f.calcValue(f.getMaxX()), f.getSegments().back().y[5]);
    EXPECT_NEAR(f.calcDerivative(f.getMinX(), 1), f.getMinSlope(), 1e-12) << f.getName();
    EXPECT_NEAR(f.calcDerivative(f.getMaxX(), 1), f.getMaxSlope(), 1e-12) << f.getName();
    for (double dx : {1e-9, 0.3, 2.0}) {
      const CurvePoint left = f.calcValueAndDerivatives(f.getMinX() - dx);
      const double tolLeft = 4 * eps * (std::abs(f.getMinX()) + dx) * std::abs(f.getMinSlope());
      EXPECT_NEAR(left.value, f.getMinY() - f.getMinSlope() * dx, tolLeft) << f.getName();
      EXPECT_EQ(left.slope, f.getMinSlope());
      EXPECT_EQ(left.curvature, 0.0);
      const CurvePoint right = f.calcValueAndDerivatives(f.getMaxX() + dx);
      const double tolRight = 4 * eps * (std::abs(f.getMaxX()) + dx) * std::abs(f.getMaxSlope());
      EXPECT_NEAR(right.value, f.getMaxY() + f.getMaxSlope() * dx, tolRight) << f.getName();
      EXPECT_EQ(right.slope, f.getMaxSlope());
      EXPECT_EQ(right.curvature, 0.0);
    }
  }
}

// Each segment ends at its joints with the joint slopes and zero curvature, so the curve is C²
// across joints and into the extrapolation; a point on a joint is evaluated at u = 0 of the
// right-hand segment.
TEST(MillardCurveDerivatives, JointsAreC2AndHalfOpen) {
  double worst = 0.0;
  for (const SmoothSegmentedFunction& f : allCurves()) {
    const std::vector<QuinticBezierSegment>& segs = f.getSegments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const double x0 = segs[i].x[0];
      EXPECT_EQ(f.findSegment(x0), int(i)) << f.getName();
      EXPECT_EQ(f.calcU(int(i), x0), 0.0) << f.getName();
      const CurvePoint p = f.calcValueAndDerivatives(x0);
      EXPECT_EQ(p.value, segs[i].y[0]);
      worst = std::max(worst, std::abs(p.curvature));
      const double u1 = f.calcU(int(i), segs[i].x[5]);
      EXPECT_EQ(u1, 1.0) << f.getName();
      if (i + 1 < segs.size()) {
        const CurvePoint before = f.calcValueAndDerivatives(std::nextafter(segs[i].x[5], -1e9));
        const CurvePoint after = f.calcValueAndDerivatives(segs[i].x[5]);
        EXPECT_NEAR(before.slope, after.slope, 1e-12 * std::max(1.0, std::abs(after.slope)));
        worst = std::max(worst, std::abs(before.curvature));
      }
    }
    EXPECT_EQ(f.findSegment(f.getMaxX()), int(segs.size()) - 1);
    EXPECT_EQ(f.findSegment(std::nextafter(f.getMaxX(), 1e9)), -1);
    EXPECT_EQ(f.findSegment(std::nextafter(f.getMinX(), -1e9)), -1);
    const CurvePoint end = f.calcValueAndDerivatives(f.getMaxX());
    EXPECT_EQ(end.value, f.getMaxY());
    worst = std::max(worst, std::abs(end.curvature));
  }
  std::printf("worst |d2f/dx2| at segment ends: %.3g\n", worst);
  EXPECT_LE(worst, 1e-9);
}

TEST(MillardCurveDerivatives, NaNGivesNaN) {
  const SmoothSegmentedFunction f = makeForceVelocityCurve({});
  const CurvePoint p = f.calcValueAndDerivatives(std::nan(""));
  EXPECT_TRUE(std::isnan(p.value));
  EXPECT_TRUE(std::isnan(p.slope));
  EXPECT_TRUE(std::isnan(p.curvature));
  EXPECT_TRUE(std::isnan(f.calcValue(std::nan(""))));
}

}  // namespace
}  // namespace musco

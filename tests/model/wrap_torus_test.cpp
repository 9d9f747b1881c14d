// WrapTorus: a path through the ring pushed inward by the tube, against the closed-form circle
// wrap of the tube's cross-section and against WrapCylinder placed (here, in a frame of its own)
// at the exact nearest circle point; the lmdif minimiser; misses and the quadrant.
#include "model/wrap_torus.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "model/wrap_cylinder.hpp"
#include "wrap_derivative_check.hpp"

namespace musco {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

WrapQuadrant quadrant(const std::string& q) { return parseWrapQuadrant(q, "test.osim", "tor"); }

double circleDistance(const Vector3d& w, double ro) {
  return std::hypot(std::hypot(w.x(), w.y()) - ro, w.z());
}

// The exact nearest line point to the circle near `u0` by golden-section search on [lo, hi].
Vector3d nearestLinePoint(const Vector3d& P1, const Vector3d& P2, double ro, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  auto d = [&](double u) { return circleDistance(P1 + u * (P2 - P1), ro); };
  for (int i = 0; i < 200; ++i) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (d(x1) < d(x2))
      hi = x2;
    else
      lo = x1;
  }
  return P1 + 0.5 * (lo + hi) * (P2 - P1);
}

// WrapCylinder (radius ri, quadrant "+x" toward the torus axis) at the circle point nearest w,
// in a frame built here: x toward the axis, z along +tangent, y = z × x (not the torus' own
// frame, whose z is the opposite tangent).
WrapResult cylinderAt(const Vector3d& w, double ri, double ro, const Vector3d& P1,
                      const Vector3d& P2, Vector3d& c, Matrix3d& R) {
  const Vector3d radial = Vector3d(w.x(), w.y(), 0).normalized();
  c = ro * radial;
  R.col(0) = -radial;
  R.col(2) = Vector3d(-radial.y(), radial.x(), 0);
  R.col(1) = R.col(2).cross(R.col(0));
  return wrapCylinder(R.transpose() * (P1 - c), R.transpose() * (P2 - c), ri, 10000.0,
                      quadrant("+x"), true);
}

TEST(WrapTorus, LmdifFindsRootsAndMinima) {
  int nfev = 0;
  const double root =
      internal::lmdif1([](double x) { return x * x - 2.0; }, 1.0, 1e-4, 1e-4, 500, 0.2, &nfev);
  std::printf("lmdif root of x² − 2: %.10f (error %.2e, %d evaluations)\n", root,
              root - std::sqrt(2.0), nfev);
  EXPECT_NEAR(root, std::sqrt(2.0), 1e-4);
  // A residual with a non-zero minimum: |f| is minimised at x = 0.3 to within the tolerances.
  const double xmin = internal::lmdif1([](double x) { return 1.0 + (x - 0.3) * (x - 0.3); }, 0.0,
                                       1e-4, 1e-4, 500, 0.2, &nfev);
  std::printf("lmdif minimum of 1 + (x − 0.3)²: %.8f (error %.2e, %d evaluations)\n", xmin,
              xmin - 0.3, nfev);
  EXPECT_NEAR(xmin, 0.3, 1e-2);
  EXPECT_LE(nfev, 500);
}

TEST(WrapTorus, PathThroughTheRingWrapsTheInnerSideOfTheTube) {
  // Circle radius ro = 0.1 in z = 0, tube radius ri = 0.02. A line parallel to z at x = 0.09,
  // y = 0 would cut the tube; the path goes round its inner (hole) side. In the y = 0 plane it
  // is the circle wrap round C = (0.1, 0, 0): from P relative to C at polar angle θ and distance
  // ρ, the tangent point is at θ + acos(ri/ρ), and the arc ri·2(π − θ − acos(ri/ρ)).
  const double ro = 0.1, ri = 0.02;
  const Vector3d P1(0.09, 0, 0.1), P2(0.09, 0, -0.1);
  const WrapResult r = wrapTorus(P1, P2, ri, ro, quadrant("all"), true);
  ASSERT_EQ(r.code, WrapCode::wrapped);
  ASSERT_TRUE(r.hasSurface);
  const double qx = P1.x() - ro, qz = P1.z();
  const double theta = std::atan2(qz, qx), rho = std::hypot(qx, qz);
  const double psi = theta + std::acos(ri / rho);
  const Vector3d r1Exact(ro + ri * std::cos(psi), 0, ri * std::sin(psi));
  const Vector3d r2Exact(r1Exact.x(), 0, -r1Exact.z());
  const double arcExact = ri * 2 * (M_PI - psi);
  std::printf(
      "torus through the ring: arc %.12f vs circle %.12f (diff %.2e m), tangent points "
      "%.2e, %.2e m\n",
      r.arc, arcExact, r.arc - arcExact, (r.r1 - r1Exact).norm(), (r.r2 - r2Exact).norm());
  EXPECT_NEAR(r.arc, arcExact, 1e-12);
  EXPECT_LT((r.r1 - r1Exact).norm(), 1e-12);
  EXPECT_LT((r.r2 - r2Exact).norm(), 1e-12);
  EXPECT_LT(r.r1.x(), ro);  // the hole side
}

TEST(WrapTorus, SkewPathMatchesTheCylinderAtTheNearestCirclePoint) {
  const double ro = 0.1, ri = 0.02;
  const Vector3d P1(0.07, -0.05, 0.1), P2(0.1, 0.04, -0.08);
  const WrapResult r = wrapTorus(P1, P2, ri, ro, quadrant("all"), true);
  ASSERT_EQ(r.code, WrapCode::wrapped);
  ASSERT_TRUE(r.hasSurface);
  // The exact nearest line point (the distance has a single minimum on this segment).
  const Vector3d w = nearestLinePoint(P1, P2, ro, 0.0, 1.0);
  const Vector3d wLm = internal::torusClosestLinePoint(P1, P2, ro);
  Vector3d c;
  Matrix3d R;
  const WrapResult cyl = cylinderAt(w, ri, ro, P1, P2, c, R);
  ASSERT_TRUE(cyl.hasSurface);
  const Vector3d r1 = c + R * cyl.r1, r2 = c + R * cyl.r2;
  std::printf(
      "skew torus path: lmdif line point off the exact one by %.2e m (distance to the "
      "circle %.9f vs %.9f); arc %.9f vs cylinder at the exact point %.9f (diff %.2e m), "
      "tangent points %.2e, %.2e m\n",
      (wLm - w).norm(), circleDistance(wLm, ro), circleDistance(w, ro), r.arc, cyl.arc,
      r.arc - cyl.arc, (r.r1 - r1).norm(), (r.r2 - r2).norm());
  // lmdif stops at relative tolerances 1e-4: its line point is good to ~1e-4 of the segment
  // length (0.2 m), which moves the cylinder axis and the tangent points by at most that much.
  EXPECT_LT((wLm - w).norm(), 2e-5);
  EXPECT_NEAR(r.arc, cyl.arc, 2e-5);
  EXPECT_LT((r.r1 - r1).norm(), 2e-5);
  EXPECT_LT((r.r2 - r2).norm(), 2e-5);
}

TEST(WrapTorus, PathsClearOfTheTubeDoNotWrap) {
  const double ro = 0.1, ri = 0.02;
  // Through the hole near the axis, and far above the hole: the cylinder does not wrap, and
  // OpenSim's torus still returns `wrapped`, with no surface (NaN tangent points, never kept).
  for (const auto& seg : {std::make_pair(Vector3d(0.01, 0, 0.3), Vector3d(0.01, 0, -0.3)),
                          std::make_pair(Vector3d(-0.05, 0.01, 0.5), Vector3d(0.05, 0.01, 0.5))}) {
    const WrapResult r = wrapTorus(seg.first, seg.second, ri, ro, quadrant("all"), true);
    EXPECT_EQ(r.code, WrapCode::wrapped);
    EXPECT_FALSE(r.hasSurface);
    EXPECT_TRUE(std::isnan(r.r1.x()));
  }
}

TEST(WrapTorus, QuadrantNeedsTheNearestPointOnTheActiveSide) {
  const double ro = 0.1, ri = 0.02;
  // The tube cut at x = −0.09: nearest line point (−0.09, 0, 0).
  const Vector3d P1(-0.09, 0, 0.1), P2(-0.09, 0, -0.1);
  EXPECT_EQ(wrapTorus(P1, P2, ri, ro, quadrant("+x"), true).code, WrapCode::noWrap);
  const WrapResult r = wrapTorus(P1, P2, ri, ro, quadrant("-x"), true);
  EXPECT_EQ(r.code, WrapCode::wrapped);
  EXPECT_TRUE(r.hasSurface);
  // Mirror of the ring case: the same arc.
  const WrapResult m =
      wrapTorus(Vector3d(0.09, 0, 0.1), Vector3d(0.09, 0, -0.1), ri, ro, quadrant("all"), true);
  EXPECT_NEAR(r.arc, m.arc, 1e-12);
}

TEST(WrapTorus, DerivativesMatchCentralDifferences) {
  // Through the ring and skew; lmdif's iterations (and its own forward differences) are
  // differentiated as they are computed. Central differences with h = 1e-5 m: lmdif's forward
  // difference (step 1.5e-8·|u|) makes the computed line point noisy at the 1e-13 m level, which
  // central differences at h = 1e-6 amplify to ~5e-6 (at h = 1e-5 they agree with the exact
  // derivative to ~1e-7, and at 1e-4 the truncation error shows).
  const double ro = 0.1, ri = 0.02;
  struct Config {
    const char* name;
    Vector3d P1, P2;
    const char* quadrant;
  };
  const Config configs[] = {
      {"through the ring", Vector3d(0.09, 0.003, 0.1), Vector3d(0.088, -0.002, -0.1), "all"},
      {"skew", Vector3d(0.07, -0.05, 0.1), Vector3d(0.1, 0.04, -0.08), "all"},
      {"-x", Vector3d(-0.09, 0.002, 0.1), Vector3d(-0.091, 0.0, -0.1), "-x"},
  };
  for (const Config& c : configs) {
    const WrapQuadrant q = quadrant(c.quadrant);
    const auto wrap = [&](const auto& a, const auto& b) {
      return wrapTorus(a, b, ri, ro, q, true);
    };
    const double e = test::maxDerivativeError(wrap, c.P1, c.P2, 1e-5);
    std::printf("torus %s: max |exact - central difference| = %.2e\n", c.name, e);
    EXPECT_LT(e, 1e-6) << c.name;
  }
}

}  // namespace
}  // namespace musco

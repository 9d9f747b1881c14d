// WrapCylinder against closed forms: planar wraps where the tangent points are exact and the
// arc is R·θ, quadrant-forced wraps round the far side, misses and the finite length.
#include "model/wrap_cylinder.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "wrap_derivative_check.hpp"

namespace musco {
namespace {

using Eigen::Vector3d;

WrapQuadrant quadrant(const std::string& q) { return parseWrapQuadrant(q, "test.osim", "cyl"); }

// Points (∓a, b, c) and a unit... radius-R cylinder about z: the near-side (top, b > 0) and
// far-side (bottom) planar path lengths in closed form.
struct Symmetric {
  double a = 0.3, b = 0.02, c = 0.0, R = 0.05;
  Vector3d P1() const { return Vector3d(-a, b, c); }
  Vector3d P2() const { return Vector3d(a, b, c); }
  double rho() const { return std::hypot(a, b); }
  double tangent() const { return std::sqrt(rho() * rho() - R * R); }
  double alpha() const { return std::acos(R / rho()); }
  double beta() const { return std::atan(b / a); }
  double topArc() const { return R * (M_PI - 2 * beta() - 2 * alpha()); }
  double bottomArc() const { return R * (M_PI + 2 * beta() - 2 * alpha()); }
};

TEST(WrapCylinder, SegmentMissingTheCylinderDoesNotWrap) {
  const WrapResult r =
      wrapCylinder(Vector3d(-1, 0.2, 0), Vector3d(1, 0.2, 0), 0.1, 1.0, quadrant("all"), true);
  EXPECT_EQ(r.code, WrapCode::noWrap);
  EXPECT_FALSE(r.hasSurface);
}

TEST(WrapCylinder, EndPointInsideIsInsideRadius) {
  const WrapResult r =
      wrapCylinder(Vector3d(0.01, 0.0, 0.3), Vector3d(1, 0.0, 0), 0.1, 1.0, quadrant("all"), true);
  EXPECT_EQ(r.code, WrapCode::insideRadius);
}

TEST(WrapCylinder, SymmetricPlanarWrapHasArcRTheta) {
  for (double c : {0.0, 0.17}) {
    Symmetric s;
    s.c = c;
    const WrapResult r = wrapCylinder(s.P1(), s.P2(), s.R, 1.0, quadrant("all"), true);
    ASSERT_EQ(r.code, WrapCode::mandatoryWrap);
    EXPECT_NEAR(r.arc, s.topArc(), 1e-12);
    EXPECT_NEAR(r.r1.head<2>().norm(), s.R, 1e-12);
    EXPECT_NEAR(r.r2.head<2>().norm(), s.R, 1e-12);
    EXPECT_NEAR(r.r1.z(), c, 1e-12);
    EXPECT_NEAR(r.r2.z(), c, 1e-12);
    EXPECT_NEAR((r.r1 - s.P1()).norm(), s.tangent(), 1e-12);
    EXPECT_NEAR((r.r2 - s.P2()).norm(), s.tangent(), 1e-12);
    EXPECT_GT(r.r1.y(), 0.0);  // over the top, the side the line passes
    // Tangency: r1 − P1 is perpendicular to the radius at r1.
    EXPECT_NEAR((r.r1 - s.P1()).dot(Vector3d(r.r1.x(), r.r1.y(), 0)), 0.0, 1e-12);
  }
}

TEST(WrapCylinder, TangentPointsBeyondTheLengthDoNotWrap) {
  Symmetric s;
  s.c = 0.6;  // both tangent points at z = 0.6 > L/2 = 0.5
  EXPECT_EQ(wrapCylinder(s.P1(), s.P2(), s.R, 1.0, quadrant("all"), true).code, WrapCode::noWrap);
  EXPECT_EQ(wrapCylinder(s.P1(), s.P2(), s.R, 1.3, quadrant("all"), true).code,
            WrapCode::mandatoryWrap);
}

TEST(WrapCylinder, ActiveQuadrantOnTheLineSideIsMandatory) {
  Symmetric s;
  const WrapResult r = wrapCylinder(s.P1(), s.P2(), s.R, 1.0, quadrant("+y"), true);
  ASSERT_EQ(r.code, WrapCode::mandatoryWrap);
  EXPECT_NEAR(r.arc, s.topArc(), 1e-12);
}

TEST(WrapCylinder, OppositeQuadrantForcesTheFarSide) {
  // Both points on the inactive (+y) side: OpenSim forces the path round the −y half, whether
  // or not the line passes through the cylinder.
  for (double b : {0.02, 0.08}) {
    Symmetric s;
    s.b = b;
    const WrapResult r = wrapCylinder(s.P1(), s.P2(), s.R, 1.0, quadrant("-y"), true);
    ASSERT_EQ(r.code, WrapCode::wrapped) << "b = " << b;
    EXPECT_NEAR(r.arc, s.bottomArc(), 1e-12) << "b = " << b;
    EXPECT_LT(r.r1.y(), 0.0);
    EXPECT_LT(r.r2.y(), 0.0);
  }
}

TEST(WrapCylinder, ConstrainedMissOnTheSameSideDoesNotWrap) {
  Symmetric s;
  s.b = 0.08;  // line misses; both points on the active side
  EXPECT_EQ(wrapCylinder(s.P1(), s.P2(), s.R, 1.0, quadrant("+y"), true).code, WrapCode::noWrap);
}

TEST(WrapCylinder, ConstrainedMissCrossingTheAxisPlaneWraps) {
  // P1 on the active (−x) side, P2 not, the line passes outside the cylinder on the +y side
  // (N12 not on the active side of y): the constrained "wrapped" case of step 6.
  const WrapResult r = wrapCylinder(Vector3d(-0.3, 0.08, 0), Vector3d(0.3, 0.08, 0), 0.05, 1.0,
                                    quadrant("-y"), true);
  EXPECT_EQ(r.code, WrapCode::wrapped);
  const WrapResult same =
      wrapCylinder(Vector3d(-0.3, 0.08, 0), Vector3d(0.3, 0.1, 0), 0.05, 1.0, quadrant("+y"), true);
  EXPECT_EQ(same.code, WrapCode::noWrap);
}

TEST(WrapCylinder, HelixLengthCombinesArcAndAxialRise) {
  // A non-planar wrap: the result is OpenSim's slid tangent points joined by a helix,
  // ℓ = √((Rθ)² + Δz²) with θ the angle between the radii of r1 and r2.
  const Vector3d P1(-0.3, 0.02, -0.1), P2(0.25, 0.01, 0.12);
  const double R = 0.05;
  for (bool single : {true, false}) {
    const WrapResult r = wrapCylinder(P1, P2, R, 1.0, quadrant("all"), single);
    ASSERT_EQ(r.code, WrapCode::mandatoryWrap);
    const double theta = std::acos(r.r1.head<2>().normalized().dot(r.r2.head<2>().normalized()));
    EXPECT_NEAR(r.arc, std::hypot(R * theta, r.r2.z() - r.r1.z()), 1e-12);
    EXPECT_NEAR(r.r1.head<2>().norm(), R, 1e-12);
    EXPECT_NEAR(r.r2.head<2>().norm(), R, 1e-12);
    // The wrapped path is longer than the straight line, and shorter than going round.
    const double L = (r.r1 - P1).norm() + r.arc + (P2 - r.r2).norm();
    EXPECT_GT(L, (P2 - P1).norm());
    EXPECT_LT(L, (P2 - P1).norm() + M_PI * R);
  }
}

TEST(WrapCylinder, RefinementMovesTangentPointsTowardTangency) {
  // With ≥ 2 wraps OpenSim nudges r1, r2 along the generators until the straight parts meet
  // the helix within 0.1°; the single-wrap result is not tangent.
  const Vector3d P1(-0.3, 0.02, -0.1), P2(0.25, 0.01, 0.12);
  const WrapResult single = wrapCylinder(P1, P2, 0.05, 1.0, quadrant("all"), true);
  const WrapResult multi = wrapCylinder(P1, P2, 0.05, 1.0, quadrant("all"), false);
  auto kink = [&](const WrapResult& r) {
    // angle between the incoming line and the helix's axial slope at r1
    const double a = std::acos((r.r1 - P1).normalized().z());
    const double slope = (r.r2.z() - r.r1.z()) / r.arc;
    return std::abs(a - std::acos(slope));
  };
  std::printf("single-wrap kink %.3e rad, refined %.3e rad\n", kink(single), kink(multi));
  EXPECT_LT(kink(multi), kink(single));
  EXPECT_LT(kink(multi), 0.01);
}

TEST(WrapQuadrant, ParsesOpenSimSpellings) {
  for (const char* s : {"x", "+x", "X", "+X"}) {
    const WrapQuadrant q = quadrant(s);
    EXPECT_TRUE(q.constrained);
    EXPECT_EQ(q.axis, 0);
    EXPECT_EQ(q.sign, 1);
  }
  EXPECT_EQ(quadrant("-Y").axis, 1);
  EXPECT_EQ(quadrant("-Y").sign, -1);
  EXPECT_EQ(quadrant("-z").axis, 2);
  for (const char* s : {"all", "All", "ALL", "Unassigned"}) EXPECT_FALSE(quadrant(s).constrained);
  try {
    quadrant("w");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.osim: cyl: quadrant 'w'"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(quadrant("+y").onActiveSide(Vector3d(0, 0.0, 0)));  // sgn(0) = +1
  EXPECT_FALSE(quadrant("-y").onActiveSide(Vector3d(0, 0.0, 0)));
}

TEST(WrapCylinder, DerivativesMatchCentralDifferences) {
  // Tangent points, arc and wrapped length along each coordinate of P1, P2: planar, helical
  // (with and without the multi-wrap refinement), quadrant-mandatory and forced round the far
  // side. No end point at z = 0: there OpenSim's slide test (which
  // takes the axis foot a2 as a direction, step 9) degenerates and the function jumps.
  struct Config {
    const char* name;
    Vector3d P1, P2;
    const char* quadrant;
    bool single;
  };
  const Config configs[] = {
      {"planar", Vector3d(-0.3, 0.02, 0.01), Vector3d(0.3, 0.02, 0.004), "all", true},
      {"helix", Vector3d(-0.3, 0.02, -0.1), Vector3d(0.25, 0.01, 0.12), "all", true},
      {"helix refined", Vector3d(-0.3, 0.02, -0.1), Vector3d(0.25, 0.01, 0.12), "all", false},
      {"+y mandatory", Vector3d(-0.3, 0.02, 0.03), Vector3d(0.3, 0.025, -0.02), "+y", true},
      {"-y far side", Vector3d(-0.3, 0.08, 0.03), Vector3d(0.3, 0.07, -0.02), "-y", true},
      {"-y far side refined", Vector3d(-0.3, 0.02, 0.03), Vector3d(0.3, 0.025, -0.02), "-y", false},
  };
  double worst = 0;
  for (const Config& c : configs) {
    const WrapQuadrant q = quadrant(c.quadrant);
    const auto wrap = [&](const auto& a, const auto& b) {
      return wrapCylinder(a, b, 0.05, 1.0, q, c.single);
    };
    const double e = test::maxDerivativeError(wrap, c.P1, c.P2);
    std::printf("cylinder %s: max |exact - central difference| = %.2e\n", c.name, e);
    EXPECT_LT(e, 1e-6) << c.name;
    worst = std::max(worst, e);
  }
  std::printf("cylinder: derivatives within %.2e of central differences\n", worst);
}

}  // namespace
}  // namespace musco

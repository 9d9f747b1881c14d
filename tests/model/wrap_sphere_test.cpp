// WrapSphere: great-circle arcs in closed form, misses, and OpenSim's negative far-side arc.
#include "model/wrap_sphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "wrap_derivative_check.hpp"

namespace musco {
namespace {

using Eigen::Vector3d;

WrapQuadrant quadrant(const std::string& q) { return parseWrapQuadrant(q, "test.osim", "sph"); }

TEST(WrapSphere, GreatCircleArc) {
  // P = (∓a, b, 0): in the plane z = 0 the wrap is the circle case, arc R(π − 2β − 2α).
  const double a = 0.3, b = 0.02, R = 0.05;
  const double rho = std::hypot(a, b), alpha = std::acos(R / rho), beta = std::atan(b / a);
  const WrapResult r = wrapSphere(Vector3d(-a, b, 0), Vector3d(a, b, 0), R, quadrant("all"));
  ASSERT_EQ(r.code, WrapCode::wrapped);
  EXPECT_NEAR(r.arc, R * (M_PI - 2 * beta - 2 * alpha), 1e-12);
  EXPECT_NEAR(r.r1.norm(), R, 1e-12);
  EXPECT_NEAR(r.r2.norm(), R, 1e-12);
  EXPECT_NEAR((r.r1 - Vector3d(-a, b, 0)).norm(), std::sqrt(rho * rho - R * R), 1e-12);
  // Out of plane: a rotated copy of the same geometry gives the same arc.
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).matrix();
  const WrapResult q =
      wrapSphere(rot * Vector3d(-a, b, 0), rot * Vector3d(a, b, 0), R, quadrant("all"));
  EXPECT_NEAR(q.arc, r.arc, 1e-12);
}

TEST(WrapSphere, SegmentMustPierce) {
  EXPECT_EQ(wrapSphere(Vector3d(-0.3, 0.06, 0), Vector3d(0.3, 0.06, 0), 0.05, quadrant("all")).code,
            WrapCode::noWrap);
  // The line pierces, but the segment stops short of the sphere.
  EXPECT_EQ(
      wrapSphere(Vector3d(-0.3, 0.02, 0), Vector3d(-0.1, 0.02, 0), 0.05, quadrant("all")).code,
      WrapCode::noWrap);
  EXPECT_EQ(wrapSphere(Vector3d(-0.3, 0.0, 0), Vector3d(0.01, 0.0, 0), 0.05, quadrant("all")).code,
            WrapCode::insideRadius);
}

TEST(WrapSphere, FarSideArcIsNegativeAsInOpenSim) {
  // Ends above the centre, both on the inactive (+y) side of a "-y" sphere, close enough that
  // the forced wrap goes more than half way round: OpenSim's arc is then −R(2π − φ), the
  // long-way arc R(π + 2β − 2α), negated.
  const double a = 0.04, b = 0.04, R = 0.05;
  const double rho = std::hypot(a, b), alpha = std::acos(R / rho), beta = std::atan(b / a);
  const WrapResult r = wrapSphere(Vector3d(-a, b, 0), Vector3d(a, b, 0), R, quadrant("-y"));
  ASSERT_EQ(r.code, WrapCode::wrapped);
  std::printf("far-side arc %.6f m (long-way arc %.6f m)\n", r.arc,
              R * (M_PI + 2 * beta - 2 * alpha));
  EXPECT_NEAR(r.arc, -R * (M_PI + 2 * beta - 2 * alpha), 1e-12);
  // The near-side wrap of the same ends, unconstrained, is positive: R(π − 2β − 2α).
  const WrapResult n = wrapSphere(Vector3d(-a, b, 0), Vector3d(a, b, 0), R, quadrant("all"));
  EXPECT_NEAR(n.arc, R * (M_PI - 2 * beta - 2 * alpha), 1e-12);
  // One end on the active side: mandatory.
  EXPECT_EQ(wrapSphere(Vector3d(-0.3, -0.02, 0), Vector3d(0.3, 0.03, 0), R, quadrant("-y")).code,
            WrapCode::mandatoryWrap);
}

TEST(WrapSphere, DerivativesMatchCentralDifferences) {
  // Unconstrained and with a quadrant on either side.
  struct Config {
    const char* name;
    Vector3d P1, P2;
    const char* quadrant;
  };
  const Config configs[] = {
      {"unconstrained", Vector3d(-0.3, 0.02, 0.01), Vector3d(0.25, 0.01, -0.03), "all"},
      {"quadrant +y", Vector3d(-0.3, 0.02, 0.01), Vector3d(0.25, 0.01, -0.03), "+y"},
      {"quadrant -y", Vector3d(-0.3, 0.02, 0.01), Vector3d(0.25, 0.01, -0.03), "-y"},
  };
  for (const Config& c : configs) {
    const WrapQuadrant q = quadrant(c.quadrant);
    const auto wrap = [&](const auto& a, const auto& b) { return wrapSphere(a, b, 0.05, q); };
    const double e = test::maxDerivativeError(wrap, c.P1, c.P2);
    std::printf("sphere %s: max |exact - central difference| = %.2e\n", c.name, e);
    EXPECT_LT(e, 1e-6) << c.name;
  }
}

}  // namespace
}  // namespace musco

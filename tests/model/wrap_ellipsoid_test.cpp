// WrapEllipsoid against closed forms computed here, independently of the routine: a sphere's
// great-circle arc, a planar ellipse arc integrated numerically, the closest-point Newton
// against a brute-force search, misses, inside points and a quadrant-forced wrap.
//
// The arc is a chord polygon: for N equal angle steps of a circle arc Rφ the polygon is
// N·2R·sin(φ/2N) = Rφ(1 − (φ/N)²/24 + …), so the discretisation error is Rφ³/(24N²), with
// N = floor(|r1 − r2| / 1 mm). The tangent points come from a Gauss–Newton solve stopped at a
// residual SSQ of 1e-8 in the scaled units (residuals up to 1e-4), so they are only as exact as
// that solve: the tests measure and print both.
#include "model/wrap_ellipsoid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/error.hpp"
#include "wrap_derivative_check.hpp"

namespace musco {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

WrapQuadrant quadrant(const std::string& q) { return parseWrapQuadrant(q, "test.osim", "ell"); }

// Tangent points from P (outside) to the ellipse x²/a² + y²/b² = 1: the points of the ellipse
// on the polar line x·Px/a² + y·Py/b² = 1, in closed form through the parametric angle.
void ellipseTangents(double a, double b, const Vector2d& P, Vector2d& t1, Vector2d& t2) {
  // cos θ·Px/a + sin θ·Py/b = 1  ⇒  θ = φ ± acos(1/ρ), with (Px/a, Py/b) = ρ(cos φ, sin φ).
  const double X = P.x() / a, Y = P.y() / b;
  const double rho = std::hypot(X, Y), phi = std::atan2(Y, X), d = std::acos(1.0 / rho);
  t1 = Vector2d(a * std::cos(phi + d), b * std::sin(phi + d));
  t2 = Vector2d(a * std::cos(phi - d), b * std::sin(phi - d));
}

double parametricAngle(double a, double b, const Vector2d& p) {
  return std::atan2(p.y() / b, p.x() / a);
}

// Arc length of the ellipse between parametric angles th0 < th1 (composite Simpson, 20000
// intervals: error far below 1e-12 m for these sizes).
double ellipseArc(double a, double b, double th0, double th1) {
  const int n = 20000;
  const double h = (th1 - th0) / n;
  auto speed = [&](double t) { return std::hypot(a * std::sin(t), b * std::cos(t)); };
  double s = speed(th0) + speed(th1);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * speed(th0 + i * h);
  return s * h / 3.0;
}

// The chord polygon of the ellipse through the points on rays from the centre at N equal polar
// angle steps between the polar angles of p1 and p2 (the short way).
double ellipsePolygon(double a, double b, const Vector2d& p1, const Vector2d& p2, int N) {
  const double al1 = std::atan2(p1.y(), p1.x()), al2 = std::atan2(p2.y(), p2.x());
  double dal = al2 - al1;
  if (dal > M_PI) dal -= 2 * M_PI;
  if (dal < -M_PI) dal += 2 * M_PI;
  auto onRay = [&](double al) {
    const double c = std::cos(al), s = std::sin(al);
    const double r = 1.0 / std::sqrt(c * c / (a * a) + s * s / (b * b));
    return Vector2d(r * c, r * s);
  };
  double len = 0.0;
  Vector2d prev = p1;
  for (int i = 1; i <= N; ++i) {
    const Vector2d q = i == N ? p2 : onRay(al1 + dal * i / N);
    len += (q - prev).norm();
    prev = q;
  }
  return len;
}

// OpenSim's stopping test, checked from outside: in the scaled units (factor f) the on-surface
// residual Σ(r/a)² − 1 and the tangency residual n_r·(P − r) = E3 − E2 are each within the
// SSQ ≤ 1e-8 bound (|E_i| ≤ 1e-4, so |E3 − E2| ≤ 2e-4).
void expectOpenSimStoppingTest(const Vector3d& r, const Vector3d& P, const Vector3d& dims) {
  const double f = 3.0 / dims.sum();
  const Vector3d rs = f * r, Ps = f * P, as = f * dims;
  const Vector3d nr = 2.0 * rs.cwiseQuotient(as.cwiseProduct(as));
  EXPECT_LE(std::abs(rs.cwiseQuotient(as).squaredNorm() - 1.0), 1e-4);
  EXPECT_LE(std::abs(nr.dot(Ps - rs)), 2e-4);
}

constexpr double kTight = 1e-28;  // tangent-point SSQ for the geometry checks

struct Measured {
  WrapResult tight, openSim;
  double e1 = 0, e2 = 0;  ///< OpenSim-tolerance tangent-point errors (m)
};

// Runs the wrap twice. Tangent points solved tightly: they are the exact ones and the arc is
// `polygon`, the chord polygon through them. With OpenSim's tolerance: the points pass its
// stopping test, are within 2 µm, and the arc is within 2(e1 + e2) of `polygon` (moving the ends
// by e1, e2 moves the end chords by at most that, and the interior points, whose angles are
// interpolated between the ends, by no more).
Measured checkAgainstExact(const Vector3d& P1, const Vector3d& P2, const Vector3d& dims,
                           const std::string& q, WrapMethod method, const Vector3d& r1Exact,
                           const Vector3d& r2Exact, double polygon) {
  Measured m;
  m.tight = internal::wrapEllipsoid(P1, P2, dims, quadrant(q), method, kTight);
  m.openSim = wrapEllipsoid(P1, P2, dims, quadrant(q), method);
  EXPECT_EQ(m.tight.code, WrapCode::mandatoryWrap);
  EXPECT_EQ(m.openSim.code, WrapCode::mandatoryWrap);
  EXPECT_TRUE(m.openSim.hasSurface);
  EXPECT_LT((m.tight.r1 - r1Exact).norm(), 1e-13);
  EXPECT_LT((m.tight.r2 - r2Exact).norm(), 1e-13);
  EXPECT_NEAR(m.tight.arc, polygon, 1e-13);
  m.e1 = (m.openSim.r1 - r1Exact).norm();
  m.e2 = (m.openSim.r2 - r2Exact).norm();
  expectOpenSimStoppingTest(m.openSim.r1, P1, dims);
  expectOpenSimStoppingTest(m.openSim.r2, P2, dims);
  EXPECT_LT(m.e1, 2e-6);
  EXPECT_LT(m.e2, 2e-6);
  EXPECT_NEAR(m.openSim.arc, polygon, 2 * (m.e1 + m.e2));
  return m;
}

TEST(WrapEllipsoid, SphereGivesTheGreatCircleArcUpToTheChordPolygon) {
  // Equal semi-axes R: with P = (∓d, h, 0) the exact wrap is the circle arc R(π − 2β − 2α),
  // between the tangent points at polar angles π/2 ± φ/2.
  const double d = 0.3, h = 0.02, R = 0.05;
  const double rho = std::hypot(d, h), alpha = std::acos(R / rho), beta = std::atan(h / d);
  const double phiExact = M_PI - 2 * beta - 2 * alpha, arcExact = R * phiExact;
  const Vector3d P1(-d, h, 0), P2(d, h, 0), dims(R, R, R);
  const Vector3d r1Exact(R * std::cos(M_PI / 2 + phiExact / 2),
                         R * std::sin(M_PI / 2 + phiExact / 2), 0);
  const Vector3d r2Exact(R * std::cos(M_PI / 2 - phiExact / 2),
                         R * std::sin(M_PI / 2 - phiExact / 2), 0);
  const int N = static_cast<int>((r1Exact - r2Exact).norm() / 0.001);
  const double discretisation = R * phiExact * std::pow(phiExact / N, 2) / 24;
  // The polygon of N equal steps of the great circle, N·2R·sin(φ/2N), lies below Rφ by
  // about Rφ³/(24N²).
  const double polygon = N * 2 * R * std::sin(phiExact / (2 * N));
  EXPECT_NEAR(polygon, arcExact - discretisation, 1e-3 * discretisation);
  for (WrapMethod method : {WrapMethod::hybrid, WrapMethod::midpoint, WrapMethod::axial}) {
    const Measured m = checkAgainstExact(P1, P2, dims, "all", method, r1Exact, r2Exact, polygon);
    std::printf(
        "sphere (method %d): tight solve: tangent points off by %.1e, %.1e m, arc %.9f = exact "
        "%.9f %+.2e m (predicted chord error %+.2e m, N = %d); OpenSim tolerance: tangent "
        "points off by %.2e, %.2e m, arc %+.2e m from exact\n",
        static_cast<int>(method), (m.tight.r1 - r1Exact).norm(), (m.tight.r2 - r2Exact).norm(),
        m.tight.arc, arcExact, m.tight.arc - arcExact, -discretisation, N, m.e1, m.e2,
        m.openSim.arc - arcExact);
  }
}

TEST(WrapEllipsoid, SphereArcOutOfPlaneIsTheSame) {
  // The same geometry, rotated: the same arc (tight solve: to rounding; OpenSim's tolerance:
  // to the tangent-point accuracy).
  const double R = 0.05;
  const Vector3d P1(-0.3, 0.02, 0), P2(0.3, 0.02, 0), dims(R, R, R);
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).matrix();
  const WrapResult rt =
      internal::wrapEllipsoid(P1, P2, dims, quadrant("all"), WrapMethod::hybrid, kTight);
  const WrapResult qt = internal::wrapEllipsoid(rot * P1, rot * P2, dims, quadrant("all"),
                                                WrapMethod::hybrid, kTight);
  EXPECT_NEAR(qt.arc, rt.arc, 1e-13);
  EXPECT_LT((qt.r1 - rot * rt.r1).norm(), 1e-13);
  EXPECT_LT((qt.r2 - rot * rt.r2).norm(), 1e-13);
  const WrapResult r = wrapEllipsoid(P1, P2, dims, quadrant("all"), WrapMethod::hybrid);
  const WrapResult q = wrapEllipsoid(rot * P1, rot * P2, dims, quadrant("all"), WrapMethod::hybrid);
  std::printf("rotated sphere, OpenSim tolerance: arc diff %.2e m, tangent points %.2e, %.2e m\n",
              q.arc - r.arc, (q.r1 - rot * r.r1).norm(), (q.r2 - rot * r.r2).norm());
  EXPECT_LT((q.r1 - rot * r.r1).norm(), 2e-6);
  EXPECT_LT((q.r2 - rot * r.r2).norm(), 2e-6);
  EXPECT_NEAR(q.arc, r.arc, 2 * ((q.r1 - rot * r.r1).norm() + (q.r2 - rot * r.r2).norm()));
}

TEST(WrapEllipsoid, SphereGreatCircleByFanBlendAndFrans) {
  // The hybrid method's c1 depends on μ* = max_j |n̂(P1 − P2)_j|: ≤ 0.7073 the fan alone, up to
  // 0.9 a blend of fan and Frans, above that Frans. On a sphere each gives a point of the plane
  // through P1, P2 and the centre, so the wrap is the great-circle arc whatever the chord's
  // direction. The same planar geometry as above, in the basis (ê, n̂ × ê, n̂) with ê the chord
  // direction.
  const double d = 0.3, h = 0.02, R = 0.05;
  const double rho = std::hypot(d, h), alpha = std::acos(R / rho), beta = std::atan(h / d);
  const double phi = M_PI - 2 * beta - 2 * alpha;
  const Vector3d dims(R, R, R);
  struct Dir {
    const char* branch;
    Vector3d e, n;
  };
  const Dir dirs[] = {
      {"fan (mu* 0.577)", Vector3d(1, 1, 1).normalized(), Vector3d(1, -1, 0).normalized()},
      {"blend (mu* 0.8)", Vector3d(0.8, 0.6, 0), Vector3d(0.6, -0.8, 0.5).normalized()},
      {"Frans (mu* 0.95)", Vector3d(0.95, 0.2, std::sqrt(1 - 0.95 * 0.95 - 0.04)),
       Vector3d(0, 1, -0.2 / std::sqrt(1 - 0.95 * 0.95 - 0.04)).normalized()},
  };
  for (const Dir& dir : dirs) {
    const Vector3d e = dir.e, up = (dir.n - dir.n.dot(e) * e).normalized().cross(e);
    auto at = [&](double x, double y) { return Vector3d(x * e + y * up); };
    const Vector3d P1 = at(-d, h), P2 = at(d, h);
    const Vector3d r1Exact = at(R * std::cos(M_PI / 2 + phi / 2), R * std::sin(M_PI / 2 + phi / 2));
    const Vector3d r2Exact = at(R * std::cos(M_PI / 2 - phi / 2), R * std::sin(M_PI / 2 - phi / 2));
    const int N = static_cast<int>((r1Exact - r2Exact).norm() / 0.001);
    const Measured m = checkAgainstExact(P1, P2, dims, "all", WrapMethod::hybrid, r1Exact, r2Exact,
                                         N * 2 * R * std::sin(phi / (2 * N)));
    std::printf(
        "sphere, %s: tight solve tangent points off by %.1e, %.1e m; OpenSim "
        "tolerance: tangent points off by %.2e, %.2e m\n",
        dir.branch, (m.tight.r1 - r1Exact).norm(), (m.tight.r2 - r2Exact).norm(), m.e1, m.e2);
  }
}

TEST(WrapEllipsoid, ElongatedAlongThePlaneNormalGivesThePlanarEllipseArc) {
  // Semi-axes (a, b, c) with c ≫ a, b and P1, P2 in z = 0: by symmetry the wrap lies in z = 0
  // on the ellipse x²/a² + y²/b² = 1, between the tangent points from P1 and P2.
  const double a = 0.06, b = 0.035, c = 0.3;
  const Vector3d P1(-0.25, 0.01, 0), P2(0.2, 0.02, 0), dims(a, b, c);
  Vector2d t1a, t1b, t2a, t2b;
  ellipseTangents(a, b, P1.head<2>(), t1a, t1b);
  ellipseTangents(a, b, P2.head<2>(), t2a, t2b);
  // The wrap passes over the top (+y): from P1 (left) the upper tangent point, likewise P2.
  const Vector2d r1e = t1a.y() > t1b.y() ? t1a : t1b;
  const Vector2d r2e = t2a.y() > t2b.y() ? t2a : t2b;
  const Vector3d r1Exact(r1e.x(), r1e.y(), 0), r2Exact(r2e.x(), r2e.y(), 0);
  const double th1 = parametricAngle(a, b, r1e), th2 = parametricAngle(a, b, r2e);
  const double arcExact = ellipseArc(a, b, std::min(th1, th2), std::max(th1, th2));
  const int N = static_cast<int>((r1e - r2e).norm() / 0.001);
  const double polygonExact = ellipsePolygon(a, b, r1e, r2e, N);

  for (WrapMethod method : {WrapMethod::hybrid, WrapMethod::midpoint, WrapMethod::axial}) {
    const Measured m =
        checkAgainstExact(P1, P2, dims, "all", method, r1Exact, r2Exact, polygonExact);
    std::printf(
        "elongated ellipsoid (method %d): tight solve: arc %.9f, polygon through the exact "
        "points %.9f (%+.1e m), integrated arc %.9f (chord error %+.2e m, N = %d); OpenSim "
        "tolerance: tangent points off by %.2e, %.2e m, arc %+.2e m from the polygon\n",
        static_cast<int>(method), m.tight.arc, polygonExact, m.tight.arc - polygonExact, arcExact,
        m.tight.arc - arcExact, N, m.e1, m.e2, m.openSim.arc - polygonExact);
    EXPECT_NEAR(m.openSim.r1.z(), 0.0, 1e-12);
    EXPECT_NEAR(m.openSim.r2.z(), 0.0, 1e-12);
  }
  // The chord polygon lies below the true arc by its discretisation error.
  EXPECT_LT(polygonExact, arcExact);
  EXPECT_NEAR(polygonExact, arcExact, 1e-6);
}

TEST(WrapEllipsoid, ClosestPointMatchesABruteForceSearch) {
  const Vector3d a(0.9, 1.3, 0.8);
  const Vector3d pts[] = {Vector3d(2.0, 0.5, -1.0), Vector3d(0.1, 0.2, 0.05),
                          Vector3d(-0.3, 0.7, 0.2), Vector3d(0.0, 2.0, 1.0),
                          Vector3d(1.5, -0.2, 0.0)};
  for (const Vector3d& p : pts) {
    const Vector3d x = internal::closestPointOnEllipsoid(a, p);
    EXPECT_NEAR(x.cwiseQuotient(a).squaredNorm(), 1.0, 1e-8);
    // Brute force over the surface (θ, φ grid refined twice around the best sample).
    double best = 1e300, bu = 0, bv = 0, span = M_PI;
    for (int level = 0; level < 4; ++level) {
      const double cu = bu, cv = bv;
      for (int i = -200; i <= 200; ++i)
        for (int j = -200; j <= 200; ++j) {
          const double u = cu + span * i / 200, v = cv + span / 2 * j / 200;
          const Vector3d y(a.x() * std::cos(v) * std::cos(u), a.y() * std::cos(v) * std::sin(u),
                           a.z() * std::sin(v));
          const double dist = (y - p).norm();
          if (dist < best) {
            best = dist;
            bu = u;
            bv = v;
          }
        }
      span /= 50;
    }
    std::printf("closest point to (%.2f, %.2f, %.2f): distance %.9f vs brute force %.9f\n", p.x(),
                p.y(), p.z(), (x - p).norm(), best);
    EXPECT_NEAR((x - p).norm(), best, 1e-7);
  }
}

TEST(WrapEllipsoid, MissesAndInsidePoints) {
  const Vector3d a(0.05, 0.04, 0.03);
  // The segment passes above the ellipsoid.
  EXPECT_EQ(wrapEllipsoid(Vector3d(-0.3, 0.05, 0), Vector3d(0.3, 0.05, 0), a, quadrant("all"),
                          WrapMethod::hybrid)
                .code,
            WrapCode::noWrap);
  // The line pierces but the segment stops short.
  EXPECT_EQ(wrapEllipsoid(Vector3d(-0.3, 0.01, 0), Vector3d(-0.1, 0.01, 0), a, quadrant("all"),
                          WrapMethod::hybrid)
                .code,
            WrapCode::noWrap);
  // End points on the same ray from the centre.
  EXPECT_EQ(wrapEllipsoid(Vector3d(0.1, 0.1, 0.1), Vector3d(0.2, 0.2, 0.2), a, quadrant("all"),
                          WrapMethod::hybrid)
                .code,
            WrapCode::noWrap);
  const WrapResult in = wrapEllipsoid(Vector3d(-0.3, 0.0, 0), Vector3d(0.01, 0.0, 0), a,
                                      quadrant("all"), WrapMethod::hybrid);
  EXPECT_EQ(in.code, WrapCode::insideRadius);
  EXPECT_FALSE(in.hasSurface);
}

TEST(WrapEllipsoid, QuadrantForcesTheWrapRoundTheActiveSide) {
  // P = (∓d, h, 0) above a sphere-like ellipsoid: unconstrained the path goes over the top,
  // R(π − 2β − 2α), from polar angle π − β − α to β + α; with quadrant "-y" it is forced under,
  // the long way R(π + 2β − 2α), from π − β + α to β − α.
  const double d = 0.1, h = 0.02, R = 0.05;
  const double rho = std::hypot(d, h), alpha = std::acos(R / rho), beta = std::atan(h / d);
  const Vector3d P1(-d, h, 0), P2(d, h, 0), dims(R, R, R);
  auto onCircle = [&](double ang) { return Vector3d(R * std::cos(ang), R * std::sin(ang), 0); };
  struct Case {
    const char* quadrant;
    double arc;
    Vector3d r1, r2;
  };
  const Case cases[] = {
      {"all", R * (M_PI - 2 * beta - 2 * alpha), onCircle(M_PI - beta - alpha),
       onCircle(beta + alpha)},
      {"+y", R * (M_PI - 2 * beta - 2 * alpha), onCircle(M_PI - beta - alpha),
       onCircle(beta + alpha)},
      {"-y", R * (M_PI + 2 * beta - 2 * alpha), onCircle(M_PI - beta + alpha),
       onCircle(beta - alpha)},
  };
  for (const Case& c : cases) {
    const int N = static_cast<int>((c.r1 - c.r2).norm() / 0.001);
    const double phi = c.arc / R, polygon = N * 2 * R * std::sin(phi / (2 * N));
    const Measured m =
        checkAgainstExact(P1, P2, dims, c.quadrant, WrapMethod::hybrid, c.r1, c.r2, polygon);
    std::printf(
        "quadrant %s: exact arc %.9f; tight solve %+.2e m (chord polygon %+.2e m, N = %d); "
        "OpenSim tolerance: tangent points off by %.2e, %.2e m, arc %+.2e m\n",
        c.quadrant, c.arc, m.tight.arc - c.arc, polygon - c.arc, N, m.e1, m.e2,
        m.openSim.arc - c.arc);
  }
}

TEST(WrapEllipsoid, MethodNames) {
  EXPECT_EQ(parseWrapMethod("hybrid", "m.osim", "pw"), WrapMethod::hybrid);
  EXPECT_EQ(parseWrapMethod("Midpoint", "m.osim", "pw"), WrapMethod::midpoint);
  EXPECT_EQ(parseWrapMethod("AXIAL", "m.osim", "pw"), WrapMethod::axial);
  EXPECT_EQ(parseWrapMethod("Unassigned", "m.osim", "pw"), WrapMethod::hybrid);
  try {
    parseWrapMethod("spiral", "m.osim", "pw");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'spiral' is not one of hybrid, midpoint, axial"),
              std::string::npos);
  }
}

TEST(WrapEllipsoid, DerivativesMatchCentralDifferences) {
  // Every method (hybrid through the fan, the blend and Frans), a quadrant;
  // OpenSim's loose tangent-point solve included (its iteration counts do not change within h).
  struct Config {
    const char* name;
    Vector3d P1, P2, dims;
    const char* quadrant;
    WrapMethod method;
  };
  const Vector3d dims(0.06, 0.035, 0.05);
  const Config configs[] = {
      {"hybrid Frans (mu* 0.997)", Vector3d(-0.25, 0.01, 0.02), Vector3d(0.2, 0.02, -0.01), dims,
       "all", WrapMethod::hybrid},
      {"midpoint", Vector3d(-0.25, 0.01, 0.02), Vector3d(0.2, 0.02, -0.01), dims, "all",
       WrapMethod::midpoint},
      {"axial", Vector3d(-0.25, 0.01, 0.02), Vector3d(0.2, 0.02, -0.01), dims, "all",
       WrapMethod::axial},
      {"hybrid fan (mu* 0.684)", Vector3d(-0.15, -0.12, 0.1), Vector3d(0.15, 0.13, -0.1), dims,
       "all", WrapMethod::hybrid},
      {"hybrid blend (mu* 0.815)", Vector3d(-0.2, -0.13, 0.03), Vector3d(0.2, 0.15, -0.02), dims,
       "all", WrapMethod::hybrid},
      {"quadrant -y", Vector3d(-0.25, 0.03, 0.02), Vector3d(0.2, 0.02, -0.01), dims, "-y",
       WrapMethod::hybrid},
  };
  for (const Config& c : configs) {
    const WrapQuadrant q = quadrant(c.quadrant);
    const auto wrap = [&](const auto& a, const auto& b) {
      return wrapEllipsoid(a, b, c.dims, q, c.method);
    };
    const double e = test::maxDerivativeError(wrap, c.P1, c.P2);
    std::printf("ellipsoid %s: max |exact - central difference| = %.2e\n", c.name, e);
    EXPECT_LT(e, 1e-6) << c.name;
  }
}

}  // namespace
}  // namespace musco

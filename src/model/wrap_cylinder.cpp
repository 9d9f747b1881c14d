#include "model/wrap_cylinder.hpp"

#include <cmath>

namespace musco {
namespace {

using Eigen::Vector3d;
using wrapmath::dsign;
using wrapmath::unitOrZero;

const Vector3d kAxis(0, 0, 1);

Vector3d axisFoot(const Vector3d& p) { return Vector3d(0, 0, p.z()); }

double angleBetween(const Vector3d& a, const Vector3d& b) {
  return std::acos(unitOrZero(a).dot(unitOrZero(b)));
}

// Step 12's adjust(P, r, w): move r along its generator toward tangency with the helix.
bool adjustTangentPoint(const Vector3d& pt, Vector3d& r, const Vector3d& w) {
  const double alpha = std::acos(unitOrZero(r - pt).dot(kAxis));
  const double omega = std::acos(unitOrZero(w - r).dot(kAxis));
  if (!(std::abs(alpha - omega) > 0.0017453292519943296)) return false;
  Vector3d onMuscle, onGenerator;
  double s, t;
  wrapmath::intersectLines(pt, w, r, r + kAxis, onMuscle, s, onGenerator, t);
  r += 1.5 * (onGenerator - r);
  return true;
}

struct Helix {
  Vector3d r1;
  double theta = 0, dz = 0, sense = 1;
  Vector3d at(double t) const { return at(r1, t); }
  // The helix point at t started from `start` instead of r1, with this helix's θ and Δz.
  Vector3d at(const Vector3d& start, double t) const {
    const double a = sense * t * theta;
    const double c = std::cos(a), s = std::sin(a);
    return Vector3d(c * start.x() - s * start.y(), s * start.x() + c * start.y(),
                    start.z() + t * dz);
  }
};

// Step 11: the helix from r1 to r2 and its length.
Helix makeHelix(const Vector3d& r1, const Vector3d& r2, double radius, bool longWrap, double& arc) {
  Helix h;
  h.r1 = r1;
  h.dz = r2.z() - r1.z();
  const Vector3d u = r1 - axisFoot(r1), v = r2 - axisFoot(r2);
  h.theta = std::atan2(kAxis.dot(u.cross(v)), u.dot(v));
  if (longWrap) {
    // OpenSim: θ = 2π − θ, so a negative θ gives more than one turn (reproduced).
    h.theta = 2 * M_PI - h.theta;
    h.sense = -1;
  }
  arc = std::sqrt(radius * h.theta * radius * h.theta + h.dz * h.dz);
  return h;
}

}  // namespace

WrapResult wrapCylinder(const Vector3d& P1, const Vector3d& P2, double radius, double length,
                        const WrapQuadrant& quadrant, bool singleWrap) {
  WrapResult res;
  const double R = radius, R2 = radius * radius;
  const bool constrained = quadrant.constrained;
  const int k = quadrant.axis, sgn = quadrant.sign;

  // 1. Inside test (infinite cylinder).
  const Vector3d a1 = axisFoot(P1), a2 = axisFoot(P2);
  if ((P1 - a1).squaredNorm() < R2 || (P2 - a2).squaredNorm() < R2) {
    res.code = WrapCode::insideRadius;
    return res;
  }

  // 2. Closest approach of the muscle line and the axis.
  Vector3d near12, near00;
  double t12, t00;
  wrapmath::intersectLines(P1, P2, Vector3d(0, 0, -0.5 * length), Vector3d(0, 0, 0.5 * length),
                           near12, t12, near00, t00);
  const bool hits = (near12 - near00).squaredNorm() < R2 && t12 > 0.0 && t12 < 1.0;

  WrapCode code = WrapCode::wrapped;
  // 3. Unconstrained: the segment must pass within R of the axis.
  if (!constrained) {
    if (!hits) return res;
    code = WrapCode::mandatoryWrap;
  }

  // 4. Planar tangent-point candidates.
  Vector3d r1a, r1b, r2a, r2b;
  double rho1, rho2;
  {
    Vector3d e;
    rho1 = wrapmath::normalizeOrZero(P1 - a1, e);
    double dist = R * (R / rho1);
    const Vector3d b = a1 + dist * e;
    dist = std::sqrt(R2 - dist * dist);
    const Vector3d tt = kAxis.cross(e);
    r1a = b + dist * tt;
    r1b = b - dist * tt;
  }
  {
    Vector3d e;
    rho2 = wrapmath::normalizeOrZero(P2 - a2, e);
    double dist = R * (R / rho2);
    const Vector3d b = a2 + dist * e;
    dist = std::sqrt(R2 - dist * dist);
    const Vector3d tt = kAxis.cross(e);
    r2a = b + dist * tt;
    r2b = b - dist * tt;
  }

  Vector3d r1, r2;
  bool far = false, longWrap = false;
  if (!constrained) {
    // 5. Shortest pair.
    wrapmath::selectShortestPair(a1, a2, r1a, r1b, r2a, r2b, r1, r2);
  } else {
    // 6. Code with a quadrant.
    if (quadrant.onActiveSide(P1) || quadrant.onActiveSide(P2)) {
      if (hits)
        code = WrapCode::mandatoryWrap;
      else if (dsign(P1[k]) != dsign(P2[k]) && dsign(near12[k]) != sgn)
        code = WrapCode::wrapped;
      else
        return res;
    }
    // 7. Pair selection table.
    const double alpha = angleBetween(r1a - a1, r2b - a2);
    const double beta = angleBetween(r1b - a1, r2a - a2);
    const bool A1 = quadrant.onActiveSide(r1a), B1 = quadrant.onActiveSide(r1b);
    const bool A2 = quadrant.onActiveSide(r2a), B2 = quadrant.onActiveSide(r2b);
    auto pickBA = [&] {
      r1 = r1b;
      r2 = r2a;
      far = alpha <= beta;
    };
    auto pickAB = [&] {
      r1 = r1a;
      r2 = r2b;
      far = alpha > beta;
    };
    if (A1 && B1) {
      if (A2)
        pickBA();
      else
        pickAB();
    } else if (A1) {
      pickAB();
    } else if (B1) {
      pickBA();
    } else if (A2) {
      pickBA();
    } else if (B2) {
      pickAB();
    } else {
      if (alpha > beta) {
        r1 = r1a;
        r2 = r2b;
      } else {
        r1 = r1b;
        r2 = r2a;
      }
      far = true;
    }
    longWrap = ((r1 - a1) + (r2 - a2)).dot((r1 - P1) + (r2 - P2)) < 0.0;
  }

  // 8. Apex.
  {
    const double t = rho1 / (rho1 + rho2);
    const Vector3d m = P1 + t * (P2 - P1);
    const Vector3d A = axisFoot(m);
    const Vector3d n = unitOrZero(unitOrZero(P1 - A).cross(unitOrZero(P2 - A)));
    const Vector3d v = unitOrZero(kAxis.cross(n));
    const Vector3d apexPlus = A + R * v, apexMinus = A - R * v;
    const double d1 = (apexPlus - m).norm(), d2 = (apexMinus - m).norm();
    Vector3d apex;
    if (far)
      apex = d1 < d2 ? apexMinus : apexPlus;
    else
      apex = d1 < d2 ? apexPlus : apexMinus;

    // 9. Slide r1, r2 along their generators into the plane through P1, P2 and the apex.
    const Vector3d N = unitOrZero(unitOrZero(P1 - apex).cross(unitOrZero(P2 - apex)));
    const double d = -N.dot(P1);
    Vector3d r1s, r2s;
    const bool r1Hit = wrapmath::intersectSegmentPlane(r1 - 10 * kAxis, r1 + 10 * kAxis, N, d, r1s);
    const bool r2Hit = wrapmath::intersectSegmentPlane(r2 - 10 * kAxis, r2 + 10 * kAxis, N, d, r2s);
    if (r1Hit) {
      // OpenSim passes the point a2 as the line direction (reproduced).
      const Vector3d f = wrapmath::closestPointOnLine(r1s, a1, a2);
      if ((f - a2).squaredNorm() < (a1 - a2).squaredNorm()) r1 = r1s;
    }
    if (r2Hit) {
      const Vector3d f = wrapmath::closestPointOnLine(r2s, a2, a1);
      if ((f - a1).squaredNorm() < (a2 - a1).squaredNorm()) r2 = r2s;
    }
  }

  // 10. Finite length.
  const double half = 0.5 * length;
  if ((r1.z() < -half || r1.z() > half) && (r2.z() < -half || r2.z() > half)) return res;

  // 11–12. Helix, refined toward tangency only for multi-wrap paths.
  double arc = 0;
  Helix helix = makeHelix(r1, r2, R, longWrap, arc);
  if (!singleWrap) {
    for (int restarts = 0; restarts < 100; ++restarts) {
      const int n = static_cast<int>(arc / 0.002);
      if (n < 2) break;
      const bool moved1 = adjustTangentPoint(P1, r1, helix.at(1.0 / n));
      // OpenSim samples the point near r2 after adjusting r1: the adjusted r1 rotated with the
      // unchanged θ and Δz (the spec's §2.1 step 12 samples both first). With two wraps the arc
      // enters the length at first order (path_geometry.hpp); this order takes rajagopal18's
      // med_gas_* from 8.8e-6 m to 2.2e-7 m of the reference.
      const bool moved2 = adjustTangentPoint(P2, r2, helix.at(r1, 1.0 - 1.0 / n));
      if (!moved1 && !moved2) break;
      helix = makeHelix(r1, r2, R, longWrap, arc);
    }
  }

  res.code = code;
  res.r1 = r1;
  res.r2 = r2;
  res.arc = arc;
  res.hasSurface = true;
  return res;
}

}  // namespace musco

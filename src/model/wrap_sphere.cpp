#include "model/wrap_sphere.hpp"

#include <cmath>
#include <limits>

namespace musco {

using Eigen::Vector3d;
using wrapmath::unitOrZero;

WrapResult wrapSphere(const Vector3d& P1, const Vector3d& P2, double radius,
                      const WrapQuadrant& quadrant) {
  WrapResult res;
  const double R = radius;
  // 1. Inside.
  if (P1.norm() < R || P2.norm() < R) {
    res.code = WrapCode::insideRadius;
    return res;
  }
  // 2. The segment must pierce the sphere: |P2 + λ(P1−P2)|² = R², both roots in (0, 1).
  const Vector3d d = P1 - P2;
  const double a = d.squaredNorm(), b = 2 * d.dot(P2), c = P2.squaredNorm() - R * R;
  const double disc = b * b - 4 * a * c;
  if (disc < 0.0) return res;
  const double l1 = (-b + std::sqrt(disc)) / (2 * a), l2 = (-b - std::sqrt(disc)) / (2 * a);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0)) return res;

  WrapCode code = WrapCode::wrapped;
  const Vector3d h = unitOrZero(d).cross(unitOrZero(P2));
  if (h.norm() < 1e-5) {
    // Through the centre: OpenSim reuses the previous r1/r2, NaN in 4.4.1–4.5.1.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    res.code = code;
    res.r1.setConstant(nan);
    res.r2.setConstant(nan);
    res.arc = nan;
    res.hasSurface = true;
    return res;
  }
  const Vector3d n = h.normalized();
  auto candidates = [&](const Vector3d& P, Vector3d& ra, Vector3d& rb) {
    const Vector3d y = unitOrZero(-P);
    const double ang = std::asin(R / P.norm());
    const double s = P.norm() * std::cos(ang);
    const Vector3d ny = n.cross(y);
    ra = P + s * (y * std::cos(ang) - ny * std::sin(ang));
    rb = P + s * (y * std::cos(ang) + ny * std::sin(ang));
  };
  Vector3d r1a, r1b, r2a, r2b;
  candidates(P1, r1a, r1b);
  candidates(P2, r2a, r2b);

  Vector3d r1, r2;
  wrapmath::selectShortestPair(Vector3d::Zero(), Vector3d::Zero(), r1a, r1b, r2a, r2b, r1, r2);

  bool far = false;
  if (quadrant.constrained) {
    const bool on1 = quadrant.onActiveSide(P1), on2 = quadrant.onActiveSide(P2);
    if (on1 || on2) code = WrapCode::mandatoryWrap;
    if (!(on1 && on2)) {
      const Vector3d sigma = unitOrZero(-P1 - P2);
      const bool pick1a = unitOrZero(r1a).dot(sigma) > unitOrZero(r1b).dot(sigma);
      const bool pick2a = unitOrZero(r2a).dot(sigma) > unitOrZero(r2b).dot(sigma);
      r1 = pick1a ? r1a : r1b;
      r2 = pick2a ? r2a : r2b;
      Vector3d axis = Vector3d::Zero();
      axis[quadrant.axis] = quadrant.sign;
      if (unitOrZero((r1 - P1) + (r2 - P2)).dot(axis) < 0.0) {
        r1 = pick1a ? r1b : r1a;
        r2 = pick2a ? r2b : r2a;
      }
      far = (r1 + r2).dot((r1 - P1) + (r2 - P2)) < 0.0;
    }
  }

  double phi = std::acos(std::max(-1.0, std::min(1.0, unitOrZero(r1).dot(unitOrZero(r2)))));
  if (far) phi = -(2 * M_PI - phi);  // OpenSim's negative far-side arc (reproduced)
  res.code = code;
  res.r1 = r1;
  res.r2 = r2;
  res.arc = R * phi;
  res.hasSurface = true;
  return res;
}

}  // namespace musco

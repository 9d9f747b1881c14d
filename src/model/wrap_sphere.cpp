#include "model/wrap_sphere.hpp"

#include <cmath>
#include <limits>

namespace musco {

using wrapmath::unitOrZero;

template <class T>
WrapResultT<T> wrapSphere(const Vector3T<T>& P1, const Vector3T<T>& P2, double radius,
                          const WrapQuadrant& quadrant) {
  using std::acos;
  using std::asin;
  using std::cos;
  using std::max;
  using std::min;
  using std::sin;
  using std::sqrt;
  using V = Vector3T<T>;
  WrapResultT<T> res;
  const double R = radius;
  // 1. Inside.
  if (P1.norm() < R || P2.norm() < R) {
    res.code = WrapCode::insideRadius;
    return res;
  }
  // 2. The segment must pierce the sphere: |P2 + λ(P1−P2)|² = R², both roots in (0, 1).
  const V d = P1 - P2;
  const T a = d.squaredNorm(), b = 2 * d.dot(P2), c = P2.squaredNorm() - R * R;
  const T disc = b * b - 4 * a * c;
  if (disc < 0.0) return res;
  const T l1 = (-b + sqrt(disc)) / (2 * a), l2 = (-b - sqrt(disc)) / (2 * a);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0)) return res;

  WrapCode code = WrapCode::wrapped;
  const V h = unitOrZero(d).cross(unitOrZero(P2));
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
  const V n = h.normalized();
  auto candidates = [&](const V& P, V& ra, V& rb) {
    const V y = unitOrZero(-P);
    const T ang = asin(R / P.norm());
    const T s = P.norm() * cos(ang);
    const V ny = n.cross(y);
    ra = P + s * (y * cos(ang) - ny * sin(ang));
    rb = P + s * (y * cos(ang) + ny * sin(ang));
  };
  V r1a, r1b, r2a, r2b;
  candidates(P1, r1a, r1b);
  candidates(P2, r2a, r2b);

  V r1, r2;
  wrapmath::selectShortestPair<T>(V::Zero(), V::Zero(), r1a, r1b, r2a, r2b, r1, r2);

  bool far = false;
  if (quadrant.constrained) {
    const bool on1 = quadrant.onActiveSide(P1), on2 = quadrant.onActiveSide(P2);
    if (on1 || on2) code = WrapCode::mandatoryWrap;
    if (!(on1 && on2)) {
      const V sigma = unitOrZero(-P1 - P2);
      const bool pick1a = unitOrZero(r1a).dot(sigma) > unitOrZero(r1b).dot(sigma);
      const bool pick2a = unitOrZero(r2a).dot(sigma) > unitOrZero(r2b).dot(sigma);
      r1 = pick1a ? r1a : r1b;
      r2 = pick2a ? r2a : r2b;
      V axis = V::Zero();
      axis[quadrant.axis] = quadrant.sign;
      if (unitOrZero((r1 - P1) + (r2 - P2)).dot(axis) < 0.0) {
        r1 = pick1a ? r1b : r1a;
        r2 = pick2a ? r2b : r2a;
      }
      far = (r1 + r2).dot((r1 - P1) + (r2 - P2)) < 0.0;
    }
  }

  T phi = acos(max(T(-1.0), min(T(1.0), T(unitOrZero(r1).dot(unitOrZero(r2))))));
  if (far) phi = -(2 * M_PI - phi);  // OpenSim's negative far-side arc (reproduced)
  res.code = code;
  res.r1 = r1;
  res.r2 = r2;
  res.arc = R * phi;
  res.hasSurface = true;
  return res;
}

WrapResult wrapSphere(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2, double radius,
                      const WrapQuadrant& quadrant) {
  return wrapSphere<double>(P1, P2, radius, quadrant);
}

template WrapResultT<double> wrapSphere<double>(const Vector3T<double>&, const Vector3T<double>&,
                                                double, const WrapQuadrant&);
template WrapResultT<DualL> wrapSphere<DualL>(const Vector3T<DualL>&, const Vector3T<DualL>&,
                                              double, const WrapQuadrant&);

}  // namespace musco

#include "model/wrap_cylinder.hpp"

#include <cmath>

namespace musco {
namespace {

using wrapmath::dsign;
using wrapmath::unitOrZero;

template <class T>
Vector3T<T> axisOf() {
  return Vector3T<T>(T(0.0), T(0.0), T(1.0));
}

template <class T>
Vector3T<T> axisFoot(const Vector3T<T>& p) {
  return Vector3T<T>(T(0.0), T(0.0), p.z());
}

template <class T>
T angleBetween(const Vector3T<T>& a, const Vector3T<T>& b) {
  using std::acos;
  return acos(unitOrZero(a).dot(unitOrZero(b)));
}

// Step 12's adjust(P, r, w): move r along its generator toward tangency with the helix.
template <class T>
bool adjustTangentPoint(const Vector3T<T>& pt, Vector3T<T>& r, const Vector3T<T>& w) {
  using std::abs;
  using std::acos;
  const Vector3T<T> kAxis = axisOf<T>();
  const T alpha = acos(unitOrZero(r - pt).dot(kAxis));
  const T omega = acos(unitOrZero(w - r).dot(kAxis));
  if (!(abs(alpha - omega) > 0.0017453292519943296)) return false;
  Vector3T<T> onMuscle, onGenerator;
  T s, t;
  wrapmath::intersectLines<T>(pt, w, r, r + kAxis, onMuscle, s, onGenerator, t);
  r += 1.5 * (onGenerator - r);
  return true;
}

template <class T>
struct Helix {
  Vector3T<T> r1;
  T theta = 0, dz = 0;
  double sense = 1;
  Vector3T<T> at(double t) const { return at(r1, t); }
  // The helix point at t started from `start` instead of r1, with this helix's θ and Δz.
  Vector3T<T> at(const Vector3T<T>& start, double t) const {
    using std::cos;
    using std::sin;
    const T a = sense * t * theta;
    const T c = cos(a), s = sin(a);
    return Vector3T<T>(c * start.x() - s * start.y(), s * start.x() + c * start.y(),
                       start.z() + t * dz);
  }
};

// Step 11: the helix from r1 to r2 and its length.
template <class T>
Helix<T> makeHelix(const Vector3T<T>& r1, const Vector3T<T>& r2, double radius, bool longWrap,
                   T& arc) {
  using std::atan2;
  using std::sqrt;
  Helix<T> h;
  h.r1 = r1;
  h.dz = r2.z() - r1.z();
  const Vector3T<T> u = r1 - axisFoot(r1), v = r2 - axisFoot(r2);
  h.theta = atan2(axisOf<T>().dot(u.cross(v)), u.dot(v));
  if (longWrap) {
    // OpenSim: θ = 2π − θ, so a negative θ gives more than one turn (reproduced).
    h.theta = 2 * M_PI - h.theta;
    h.sense = -1;
  }
  arc = sqrt(radius * h.theta * radius * h.theta + h.dz * h.dz);
  return h;
}

}  // namespace

template <class T>
WrapResultT<T> wrapCylinder(const Vector3T<T>& P1, const Vector3T<T>& P2, double radius,
                            double length, const WrapQuadrant& quadrant, bool singleWrap) {
  using std::sqrt;
  using V = Vector3T<T>;
  WrapResultT<T> res;
  const double R = radius, R2 = radius * radius;
  const bool constrained = quadrant.constrained;
  const int k = quadrant.axis, sgn = quadrant.sign;
  const V kAxis = axisOf<T>();

  // 1. Inside test (infinite cylinder).
  const V a1 = axisFoot(P1), a2 = axisFoot(P2);
  if ((P1 - a1).squaredNorm() < R2 || (P2 - a2).squaredNorm() < R2) {
    res.code = WrapCode::insideRadius;
    return res;
  }

  // 2. Closest approach of the muscle line and the axis.
  V near12, near00;
  T t12, t00;
  wrapmath::intersectLines<T>(P1, P2, V(T(0.0), T(0.0), T(-0.5 * length)),
                              V(T(0.0), T(0.0), T(0.5 * length)), near12, t12, near00, t00);
  const bool hits = (near12 - near00).squaredNorm() < R2 && t12 > 0.0 && t12 < 1.0;

  WrapCode code = WrapCode::wrapped;
  // 3. Unconstrained: the segment must pass within R of the axis.
  if (!constrained) {
    if (!hits) return res;
    code = WrapCode::mandatoryWrap;
  }

  // 4. Planar tangent-point candidates: from the end point P (axial offset a removed), the two
  // tangent points ra, rb of the circle of radius R; returns ρ = |P − a|.
  const auto tangentPair = [&](const V& P, const V& a, V& ra, V& rb) {
    V e;
    const T rho = wrapmath::normalizeOrZero<T>(P - a, e);
    T dist = R * (R / rho);
    const V b = a + dist * e;
    dist = sqrt(R2 - dist * dist);
    const V tt = kAxis.cross(e);
    ra = b + dist * tt;
    rb = b - dist * tt;
    return rho;
  };
  V r1a, r1b, r2a, r2b;
  const T rho1 = tangentPair(P1, a1, r1a, r1b);
  const T rho2 = tangentPair(P2, a2, r2a, r2b);

  V r1, r2;
  bool far = false, longWrap = false;
  if (!constrained) {
    // 5. Shortest pair.
    wrapmath::selectShortestPair<T>(a1, a2, r1a, r1b, r2a, r2b, r1, r2);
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
    const T alpha = angleBetween<T>(r1a - a1, r2b - a2);
    const T beta = angleBetween<T>(r1b - a1, r2a - a2);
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
    const T t = rho1 / (rho1 + rho2);
    const V m = P1 + t * (P2 - P1);
    const V A = axisFoot(m);
    const V n = unitOrZero(unitOrZero(P1 - A).cross(unitOrZero(P2 - A)));
    const V v = unitOrZero(kAxis.cross(n));
    const V apexPlus = A + R * v, apexMinus = A - R * v;
    const T d1 = (apexPlus - m).norm(), d2 = (apexMinus - m).norm();
    V apex;
    if (far)
      apex = d1 < d2 ? apexMinus : apexPlus;
    else
      apex = d1 < d2 ? apexPlus : apexMinus;

    // 9. Slide r1, r2 along their generators into the plane through P1, P2 and the apex.
    const V N = unitOrZero(unitOrZero(P1 - apex).cross(unitOrZero(P2 - apex)));
    const T d = -N.dot(P1);
    V r1s, r2s;
    const bool r1Hit =
        wrapmath::intersectSegmentPlane<T>(r1 - 10 * kAxis, r1 + 10 * kAxis, N, d, r1s);
    const bool r2Hit =
        wrapmath::intersectSegmentPlane<T>(r2 - 10 * kAxis, r2 + 10 * kAxis, N, d, r2s);
    if (r1Hit) {
      // OpenSim passes the point a2 as the line direction (reproduced).
      const V f = wrapmath::closestPointOnLine<T>(r1s, a1, a2);
      if ((f - a2).squaredNorm() < (a1 - a2).squaredNorm()) r1 = r1s;
    }
    if (r2Hit) {
      const V f = wrapmath::closestPointOnLine<T>(r2s, a2, a1);
      if ((f - a1).squaredNorm() < (a2 - a1).squaredNorm()) r2 = r2s;
    }
  }

  // 10. Finite length.
  const double half = 0.5 * length;
  if ((r1.z() < -half || r1.z() > half) && (r2.z() < -half || r2.z() > half)) return res;

  // 11–12. Helix, refined toward tangency only for multi-wrap paths.
  T arc = 0;
  Helix<T> helix = makeHelix<T>(r1, r2, R, longWrap, arc);
  if (!singleWrap) {
    for (int restarts = 0; restarts < 100; ++restarts) {
      const int n = static_cast<int>(value(arc) / 0.002);
      if (n < 2) break;
      const bool moved1 = adjustTangentPoint<T>(P1, r1, helix.at(1.0 / n));
      // OpenSim samples the point near r2 after adjusting r1: the adjusted r1 rotated with the
      // unchanged θ and Δz (the spec's §2.1 step 12 samples both first). With two wraps the arc
      // enters the length at first order (path_geometry.hpp); this order takes rajagopal18's
      // med_gas_* from 8.8e-6 m to 2.2e-7 m of the reference.
      const bool moved2 = adjustTangentPoint<T>(P2, r2, helix.at(r1, 1.0 - 1.0 / n));
      if (!moved1 && !moved2) break;
      helix = makeHelix<T>(r1, r2, R, longWrap, arc);
    }
  }

  res.code = code;
  res.r1 = r1;
  res.r2 = r2;
  res.arc = arc;
  res.hasSurface = true;
  return res;
}

WrapResult wrapCylinder(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2, double radius,
                        double length, const WrapQuadrant& quadrant, bool singleWrap) {
  return wrapCylinder<double>(P1, P2, radius, length, quadrant, singleWrap);
}

template WrapResultT<double> wrapCylinder<double>(const Vector3T<double>&, const Vector3T<double>&,
                                                  double, double, const WrapQuadrant&, bool);
template WrapResultT<DualL> wrapCylinder<DualL>(const Vector3T<DualL>&, const Vector3T<DualL>&,
                                                double, double, const WrapQuadrant&, bool);

}  // namespace musco

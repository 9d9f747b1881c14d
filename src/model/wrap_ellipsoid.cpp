#include "model/wrap_ellipsoid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.hpp"

namespace musco {
namespace {

using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::Vector4d;
using wrapmath::dsign;
using wrapmath::unitOrZero;

constexpr double kRoundoff = 2e-13;  // SimmMacros ROUNDOFF_ERROR (EQUAL_WITHIN_ERROR)
constexpr double kMuBlendMin = 0.7073, kMuBlendMax = 0.9;
constexpr int kFanSamples = 300;
constexpr double kSegmentLength = 0.001;  // arc chord length, unscaled (m)

// Graphics Gems IV 2-D case: closest point of x²/a² + y²/b² = 1 to (u, v). A point on an axis
// goes to that axis' vertex on its side.
template <class T>
void closestPointOnEllipse(double a, double b, const T& u, const T& v, T& x, T& y) {
  using std::abs;
  using std::max;
  if (abs(u) <= kRoundoff) {
    x = 0.0;
    y = v >= 0.0 ? b : -b;
    return;
  }
  if (abs(v) <= kRoundoff) {
    x = u >= 0.0 ? a : -a;
    y = 0.0;
    return;
  }
  const double a2 = a * a, b2 = b * b;
  const T a2u2 = a2 * u * u, b2v2 = b2 * v * v;
  // Start where one term of f is 1: f(t0) ≥ 0 lies left of the root of the convex, decreasing
  // f, so Newton converges monotonically.
  T t = max(T(a * abs(u) - a2), T(b * abs(v) - b2));
  for (int i = 0; i < 64; ++i) {
    const T P = t + a2, Q = t + b2;
    const T f = a2u2 / (P * P) + b2v2 / (Q * Q) - 1.0;
    x = a2 * u / P;
    y = b2 * v / Q;
    if (abs(f) < 1e-9) return;
    const T fp = 2.0 * (a2u2 / (P * P * P) + b2v2 / (Q * Q * Q));
    t += f / fp;
  }
}

template <class T>
using Vector4T = Eigen::Matrix<T, 4, 1>;
template <class T>
using Matrix4T = Eigen::Matrix<T, 4, 4>;

template <class T>
T ssqOf(const Vector4T<T>& e) {
  return e.squaredNorm();
}

// Residuals of the tangent-point system at (r, δ) for end P, plane (v, v4), ellipsoid (m, a).
template <class T>
Vector4T<T> tangentResiduals(const Vector3T<T>& r, const T& delta, const Vector3T<T>& P,
                             const Vector3d& m, const Vector3d& a, const Vector3T<T>& v,
                             const T& v4) {
  const Vector3T<T> nr = 2.0 * (r - m).cwiseQuotient(a.cwiseProduct(a));
  Vector4T<T> e;
  e[0] = v.dot(r) + v4;
  e[1] = (r - m).cwiseQuotient(a).squaredNorm() - 1.0;
  e[2] = nr.dot(r) + delta;
  e[3] = nr.dot(P) + delta;
  return e;
}

// OpenSim's calcTangentPoint: r starts at the caller's value (c1 or a piercing point).
template <class T>
void calcTangentPoint(const T& pe, Vector3T<T>& r, const Vector3T<T>& P, const Vector3d& m,
                      const Vector3d& a, const Vector3T<T>& v, const T& v4, double tolerance) {
  using std::abs;
  using std::pow;
  if (abs(pe) < 0.0001) {
    r = P;
    return;
  }
  const Vector3d a2 = a.cwiseProduct(a);
  T delta = -(2.0 * (r - m).cwiseQuotient(a2)).dot(r);
  Vector4T<T> e = tangentResiduals<T>(r, delta, P, m, a, v, v4);
  T ssq = ssqOf<T>(e), ssqo = ssq;
  double alpha = 0.01;  // damping, carried across iterations
  for (int nit = 0; ssq > tolerance && nit < 50; ++nit) {
    // J^T: rows are the unknowns (r_x, r_y, r_z, δ), columns the residuals.
    Matrix4T<T> Jt;
    for (int i = 0; i < 3; ++i) {
      Jt(i, 0) = v[i];
      Jt(i, 1) = 2.0 * (r[i] - m[i]) / a2[i];
      Jt(i, 2) = 2.0 * (2.0 * r[i] - m[i]) / a2[i];
      Jt(i, 3) = 2.0 * P[i] / a2[i];
    }
    Jt.row(3) << T(0.0), T(0.0), T(1.0), T(1.0);
    const T pcos = unitOrZero(r - P).dot(unitOrZero(m - P));
    const T dd = pcos > 0.1 ? T(1.0 - pow(pcos, 100)) : T(1.0);
    const Vector4T<T> g = -Jt * e;
    Matrix4T<T> H = Jt * Jt.transpose();

    // Damping: raise the diagonal by α (compounding, α ×4 per try) until the SSQ drops; every
    // trial step is kept, as in OpenSim.
    Vector4T<T> step = Vector4T<T>::Zero();
    for (int nit2 = 0; ssq >= ssqo && nit2 < 1000; ++nit2) {
      for (int i = 0; i < 4; ++i) H(i, i) *= 1.0 + alpha;
      step = dd * H.inverse() * g / 16.0;
      r += step.template head<3>();
      delta += step[3];
      e = tangentResiduals<T>(r, delta, P, m, a, v, v4);
      ssqo = ssq;
      ssq = ssqOf<T>(e);
      alpha *= 4.0;
    }
    alpha /= 8.0;

    // Extrapolation: add 1, 2, 4, … steps while the SSQ does not increase; undo the last.
    double fakt = 0.5;
    for (int nit2 = 0; ssq <= ssqo && nit2 < 1000; ++nit2) {
      fakt *= 2.0;
      r += fakt * step.template head<3>();
      delta += fakt * step[3];
      e = tangentResiduals<T>(r, delta, P, m, a, v, v4);
      ssqo = ssq;
      ssq = ssqOf<T>(e);
    }
    r -= fakt * step.template head<3>();
    delta -= fakt * step[3];
    e = tangentResiduals<T>(r, delta, P, m, a, v, v4);
    ssq = ssqOf<T>(e);
    ssqo = ssq;
  }
}

// OpenSim's calcDistanceOnEllipsoid: the surface polygon r1 → r2 in the plane (v, v4) and its
// length, all scaled; `factor` converts the chord to metres for the segment count.
template <class T>
std::vector<Vector3T<T>> arcPolygon(const Vector3T<T>& r1, const Vector3T<T>& r2, const Vector3d& m,
                                    const Vector3d& a, const Vector3T<T>& v, const T& v4,
                                    bool farSide, double factor, T& length) {
  using std::abs;
  using std::acos;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using V = Vector3T<T>;
  std::vector<V> pts;
  const T chord = (r1 - r2).norm();
  int numSegments = static_cast<int>(value(chord) / factor / kSegmentLength);
  if (numSegments < 1) {
    length = chord;
    pts = {r1, r2};
    return pts;
  }
  numSegments = std::min(numSegments, 499);

  int imax = 0;
  for (int i = 1; i < 3; ++i)
    if (abs(v[i]) > abs(v[imax])) imax = i;
  V ux = V::Zero();
  ux[imax] = 1.0;
  const T mu = (-v.dot(m) - v4) / v.dot(ux);
  const V a0 = m + mu * ux;

  const V ar1 = unitOrZero(r1 - a0), ar2 = unitOrZero(r2 - a0);
  const T phi0 = acos(ar1.dot(ar2));
  const T dphi = farSide ? T(-(2.0 * M_PI - phi0) / numSegments) : T(phi0 / numSegments);
  const V vsz = unitOrZero(ar1.cross(ar2));
  const V vsy = vsz.cross(ar1);

  pts.reserve(numSegments + 1);
  pts.push_back(r1);
  const V f2 = (a0 - m).cwiseQuotient(a);
  for (int i = 1; i < numSegments; ++i) {
    const T phi = i * dphi;
    const V dir = cos(phi) * ar1 + sin(phi) * vsy;
    const V f1 = dir.cwiseQuotient(a);
    const T aa = f1.dot(f1), bb = 2.0 * f1.dot(f2), cc = f2.dot(f2) - 1.0;
    const T mu3 = (-bb + sqrt(bb * bb - 4.0 * aa * cc)) / (2.0 * aa);
    pts.push_back(a0 + mu3 * dir);
  }
  pts.push_back(r2);
  length = 0.0;
  for (size_t i = 0; i + 1 < pts.size(); ++i) length += (pts[i + 1] - pts[i]).norm();
  return pts;
}

}  // namespace

WrapMethod parseWrapMethod(const std::string& text, const std::string& file,
                           const std::string& element) {
  if (text == "hybrid" || text == "Hybrid" || text == "HYBRID" || text == "Unassigned" ||
      text.empty())
    return WrapMethod::hybrid;
  if (text == "midpoint" || text == "Midpoint" || text == "MIDPOINT") return WrapMethod::midpoint;
  if (text == "axial" || text == "Axial" || text == "AXIAL") return WrapMethod::axial;
  throw InputError(file, element,
                   "wrapping method '" + text + "' is not one of hybrid, midpoint, axial");
}

namespace internal {

template <class T>
Vector3T<T> closestPointOnEllipsoid(const Vector3d& a, const Vector3T<T>& p, int specialCaseAxis) {
  using std::abs;
  using V = Vector3T<T>;
  if (specialCaseAxis < 0) {
    double minSum = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (abs(p[i]) > kRoundoff) continue;
      const double sum = a.sum() - a[i];
      if (sum < minSum) {
        minSum = sum;
        specialCaseAxis = i;
      }
    }
  }
  V x = V::Zero();
  if (specialCaseAxis >= 0) {
    const int j = (specialCaseAxis + 1) % 3, k = (specialCaseAxis + 2) % 3;
    const int lo = std::min(j, k), hi = std::max(j, k);
    closestPointOnEllipse<T>(a[lo], a[hi], p[lo], p[hi], x[lo], x[hi]);
    return x;
  }
  const Vector3d a2 = a.cwiseProduct(a);
  const V a2u2 = a2.cwiseProduct(p.cwiseProduct(p));
  T t = (a.cwiseProduct(p.cwiseAbs()) - a2).maxCoeff();
  for (int i = 0; i < 64; ++i) {
    const V P = V::Constant(t) + a2;
    const T f = a2u2.cwiseQuotient(P.cwiseProduct(P)).sum() - 1.0;
    x = a2.cwiseProduct(p).cwiseQuotient(P);
    if (abs(f) < 1e-9) break;
    const T fp = 2.0 * a2u2.cwiseQuotient(P.cwiseProduct(P).cwiseProduct(P)).sum();
    t += f / fp;
  }
  return x;
}

Vector3d closestPointOnEllipsoid(const Vector3d& a, const Vector3d& p, int specialCaseAxis) {
  return closestPointOnEllipsoid<double>(a, p, specialCaseAxis);
}

template <class T>
WrapResultT<T> wrapEllipsoid(const Vector3T<T>& P1, const Vector3T<T>& P2,
                             const Vector3d& dimensions, const WrapQuadrant& quadrant,
                             WrapMethod method, double tangentSsqTolerance) {
  using std::abs;
  using std::sqrt;
  using V = Vector3T<T>;
  WrapResultT<T> res;
  // 1. Scale so that the coordinates are near 1.
  const double factor = 3.0 / dimensions.sum();
  const V p1 = P1 * factor, p2 = P2 * factor;
  const Vector3d a = dimensions * factor;
  const Vector3d m = Vector3d::Zero();

  // 2. Early exits.
  const T p1e = (p1 - m).cwiseQuotient(a).squaredNorm() - 1.0;
  const T p2e = (p2 - m).cwiseQuotient(a).squaredNorm() - 1.0;
  if (p1e < -0.0001 || p2e < -0.0001) {
    res.code = WrapCode::insideRadius;
    return res;
  }
  const V p1p2 = p1 - p2;
  if (abs(unitOrZero(p1 - m).dot(unitOrZero(p2 - m)) - 1.0) < 0.0001) return res;
  const V f1 = p1p2.cwiseQuotient(a), f2 = (p2 - m).cwiseQuotient(a);
  const T aa = f1.dot(f1), bb = 2.0 * f1.dot(f2), cc = f2.dot(f2) - 1.0;
  const T disc = bb * bb - 4.0 * aa * cc;
  if (disc < 0.0) return res;
  const T l1 = (-bb + sqrt(disc)) / (2.0 * aa), l2 = (-bb - sqrt(disc)) / (2.0 * aa);
  if (!(0.0 < l1 && l1 < 1.0) || !(0.0 < l2 && l2 < 1.0)) return res;
  V r1 = p2 + l1 * p1p2, r2 = p2 + l2 * p1p2;

  // 3. A point c1 of the wrapping plane. Frans: where the chord crosses each coordinate plane,
  // the closest point of that plane's ellipse.
  const V r1r2 = r2 - r1;
  V t, tSv[3], tC1[3];
  for (int i = 0; i < 3; ++i) {
    t[i] = (m[i] - r1[i]) / r1r2[i];
    tSv[i] = r1 + t[i] * r1r2;
    tC1[i] = closestPointOnEllipsoid<T>(a, tSv[i], i);
  }
  V mu = unitOrZero(p1p2).cwiseAbs();
  int best = 0;
  for (int i = 1; i < 3; ++i)
    if (mu[i] > mu[best]) best = i;

  V c1 = V::Zero();
  T fanWeight = -std::numeric_limits<double>::infinity();
  if (method == WrapMethod::hybrid || method == WrapMethod::axial) {
    if (method == WrapMethod::hybrid && mu[best] > kMuBlendMin) {
      // A Frans point off the chord lies outside the ellipsoid: fade μ toward the blend limit
      // as t leaves the middle of the chord, so Frans → fan is continuous.
      const T tt = t[best];
      T fade = 1.0;
      if (tt < 0.0 || tt > 1.0)
        fade = 0.0;
      else if (tt < 0.3)
        fade = tt / 0.3;
      else if (tt > 0.7)
        fade = (1.0 - tt) / 0.3;
      mu[best] = kMuBlendMin + (mu[best] - kMuBlendMin) * fade;
    }
    if (method == WrapMethod::axial || mu[best] > kMuBlendMin) c1 = tC1[best];

    if (method == WrapMethod::hybrid && mu[best] < kMuBlendMax) {
      // Fan: the mean direction from chord samples to their closest surface points.
      V vSum = V::Zero();
      for (int i = 1; i < kFanSamples - 1; ++i) {
        const V sv = r1 + (static_cast<double>(i) / kFanSamples) * r1r2;
        vSum += unitOrZero(closestPointOnEllipsoid<T>(a, sv) - sv);
      }
      vSum /= kFanSamples - 2;
      const V fanC1 = closestPointOnEllipsoid<T>(a, r1 + 0.5 * r1r2 + vSum);
      if (mu[best] > kMuBlendMin) {
        const T s = (mu[best] - kMuBlendMin) / (kMuBlendMax - kMuBlendMin);
        c1 = closestPointOnEllipsoid<T>(a, s * c1 + (1.0 - s) * fanC1);
        fanWeight = 1.0 - s;
      } else {
        c1 = fanC1;
        fanWeight = 1.0;
      }
    }
    if (method == WrapMethod::hybrid || (t[best] > 0.0 && t[best] < 1.0)) r1 = r2 = c1;
  } else {
    c1 = closestPointOnEllipsoid<T>(a, r1 + 0.5 * r1r2);
    r1 = r2 = c1;
  }

  if (quadrant.constrained && dsign(c1[quadrant.axis]) != quadrant.sign) {
    // Start the tangent solves from the mirror of c1 on the active side; a fan point is also
    // pulled toward the dividing plane.
    c1[quadrant.axis] = -c1[quadrant.axis];
    r1 = r2 = c1;
    if (fanWeight > 0.0) {
      c1[quadrant.axis] *= 1.0 - fanWeight;
      c1 = closestPointOnEllipsoid<T>(a, c1);
    }
  }

  // 4. The wrapping plane through P1, P2 and c1.
  const V v = unitOrZero(p1p2.cross(p1 - c1));
  const T v4 = -v.dot(c1);

  // 5. Tangent points, starting from c1 (or the piercing points).
  calcTangentPoint<T>(p1e, r1, p1, m, a, v, v4, tangentSsqTolerance);
  calcTangentPoint<T>(p2e, r2, p2, m, a, v, v4, tangentSsqTolerance);

  // 6. The arc, forced round the far side if a constrained wrap leaves toward its end points.
  T length = 0.0;
  bool farSide = false;
  std::vector<V> pts = arcPolygon<T>(r1, r2, m, a, v, v4, farSide, factor, length);
  if (quadrant.constrained && pts.size() > 2) {
    const V& w1 = pts[1];
    const V& w2 = pts[pts.size() - 2];
    if (unitOrZero(p1 - r1).dot(unitOrZero(w1 - r1)) > 0.0 ||
        unitOrZero(p2 - r2).dot(unitOrZero(w2 - r2)) > 0.0) {
      farSide = true;
      pts = arcPolygon<T>(r1, r2, m, a, v, v4, farSide, factor, length);
    }
  }

  // 7. Unscale.
  res.code = WrapCode::mandatoryWrap;
  res.r1 = r1 / factor;
  res.r2 = r2 / factor;
  res.arc = length / factor;
  res.hasSurface = true;
  return res;
}

WrapResult wrapEllipsoid(const Vector3d& P1, const Vector3d& P2, const Vector3d& dimensions,
                         const WrapQuadrant& quadrant, WrapMethod method,
                         double tangentSsqTolerance) {
  return wrapEllipsoid<double>(P1, P2, dimensions, quadrant, method, tangentSsqTolerance);
}

template Vector3T<DualL> closestPointOnEllipsoid<DualL>(const Vector3d&, const Vector3T<DualL>&,
                                                        int);
template WrapResultT<DualL> wrapEllipsoid<DualL>(const Vector3T<DualL>&, const Vector3T<DualL>&,
                                                 const Vector3d&, const WrapQuadrant&, WrapMethod,
                                                 double);

}  // namespace internal

template <class T>
WrapResultT<T> wrapEllipsoid(const Vector3T<T>& P1, const Vector3T<T>& P2,
                             const Vector3d& dimensions, const WrapQuadrant& quadrant,
                             WrapMethod method) {
  return internal::wrapEllipsoid<T>(P1, P2, dimensions, quadrant, method,
                                    internal::kEllipsoidTangentSsq);
}

WrapResult wrapEllipsoid(const Vector3d& P1, const Vector3d& P2, const Vector3d& dimensions,
                         const WrapQuadrant& quadrant, WrapMethod method) {
  return wrapEllipsoid<double>(P1, P2, dimensions, quadrant, method);
}

template WrapResultT<double> wrapEllipsoid<double>(const Vector3T<double>&, const Vector3T<double>&,
                                                   const Vector3d&, const WrapQuadrant&,
                                                   WrapMethod);
template WrapResultT<DualL> wrapEllipsoid<DualL>(const Vector3T<DualL>&, const Vector3T<DualL>&,
                                                 const Vector3d&, const WrapQuadrant&, WrapMethod);

}  // namespace musco

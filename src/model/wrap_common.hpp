#pragma once
// Shared pieces of OpenSim's wrap objects, in the wrap frame W (opensim-algorithms.md §2.0;
// OpenSim/Simulation/Wrap/WrapObject.cpp, WrapMath.cpp, Common/SimmMacros.h):
//   WrapResult   the outcome of wrapLine(P1, P2): code, tangent points r1, r2 (in W, m),
//                arc length between them (m; negative for the sphere's far-side bug).
//   WrapQuadrant the `quadrant` constraint: axis k ∈ {0,1,2} and sign s = ±1; a point v is on
//                the active side iff sgn(v_k) = s, with sgn(0) = +1.
//   wrapmath::   the WrapMath helpers whose exact behaviour (tolerances, NaN cases) the
//                wrap routines rely on.
// Surface points between r1 and r2 are not stored: they never change the length.
// Every routine is a template on the scalar T: double (the evaluation) or Dual (model/dual.hpp,
// exact directional derivatives of the same function; branches decide on the value part).
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <string>

#include "model/dual.hpp"

namespace musco {

template <class T>
using Vector3T = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3T = Eigen::Matrix<T, 3, 3>;

namespace internal {
template <class T>
struct Identity {
  using type = T;
};
}  // namespace internal
/// A parameter type that takes no part in template argument deduction.
template <class T>
using NoDeduce = typename internal::Identity<T>::type;

enum class WrapCode : int { noWrap = 0, insideRadius = 1, wrapped = 2, mandatoryWrap = 3 };

template <class T>
struct WrapResultT {
  WrapCode code = WrapCode::noWrap;
  Vector3T<T> r1 = Vector3T<T>::Zero();  ///< first tangent point, in W
  Vector3T<T> r2 = Vector3T<T>::Zero();  ///< second tangent point, in W
  T arc = 0.0;                           ///< length of the surface path r1 → r2
  bool hasSurface = false;               ///< OpenSim's "wrap_pts non-empty": the pair is inserted
};
using WrapResult = WrapResultT<double>;

struct WrapQuadrant {
  bool constrained = false;
  int axis = 0;  ///< 0, 1, 2 for x, y, z
  int sign = 1;  ///< +1 or −1
  template <class V>
  bool onActiveSide(const V& v) const {
    return (v[axis] >= 0.0 ? 1 : -1) == sign;
  }
};

/// Parses OpenSim's `quadrant` strings ("x", "+x", "-X", …, "all", "Unassigned"). Throws
/// InputError naming `file` and `element` for anything else.
WrapQuadrant parseWrapQuadrant(const std::string& text, const std::string& file,
                               const std::string& element);

namespace wrapmath {

/// SimmMacros DSIGN: +1 for v ≥ 0, −1 otherwise (also −1 for NaN).
template <class T>
int dsign(const T& v) {
  return v >= 0.0 ? 1 : -1;
}

/// v/|v|, or 0 when |v| < 2.2e-16; returns |v|.
template <class T>
T normalizeOrZero(const NoDeduce<Vector3T<T>>& v, Vector3T<T>& out) {
  const T mag = v.norm();
  if (mag < 2.2e-16)
    out.setZero();
  else
    out = v / mag;
  return mag;
}
template <class Derived>
Vector3T<typename Derived::Scalar> unitOrZero(const Eigen::MatrixBase<Derived>& v) {
  Vector3T<typename Derived::Scalar> u;
  normalizeOrZero<typename Derived::Scalar>(v, u);
  return u;
}

/// Closest points of the infinite lines p1→p2 and p3→p4: pInt1 = p1 + s(p2−p1),
/// pInt2 = p3 + t(p4−p3). Parallel lines (|û1×û2|² ≤ 2e-13): s = t = NaN, points NaN, false.
template <class T>
bool intersectLines(const NoDeduce<Vector3T<T>>& p1, const NoDeduce<Vector3T<T>>& p2,
                    const NoDeduce<Vector3T<T>>& p3, const NoDeduce<Vector3T<T>>& p4,
                    Vector3T<T>& pInt1, T& s, Vector3T<T>& pInt2, T& t) {
  using std::abs;
  Vector3T<T> vec1, vec2;
  const T mag1 = normalizeOrZero<T>(p2 - p1, vec1);
  const T mag2 = normalizeOrZero<T>(p4 - p3, vec2);
  const Vector3T<T> cross = vec1.cross(vec2);
  const T denom = cross.squaredNorm();
  if (abs(denom) <= 2e-13) {
    s = t = std::numeric_limits<double>::quiet_NaN();
    pInt1.setConstant(s);
    pInt2.setConstant(s);
    return false;
  }
  Matrix3T<T> mat;
  mat.row(0) = p3 - p1;
  mat.row(1) = vec2;
  mat.row(2) = cross;
  s = mat.determinant() / denom;
  pInt1 = p1 + s * vec1;
  mat.row(1) = vec1;
  t = mat.determinant() / denom;
  pInt2 = p3 + t * vec2;
  s /= mag1;
  t /= mag2;
  return true;
}

/// Foot of `pt` on the line through `linePt` with direction `line` (normalized here; a zero
/// direction gives linePt).
template <class T>
Vector3T<T> closestPointOnLine(const NoDeduce<Vector3T<T>>& pt, const NoDeduce<Vector3T<T>>& linePt,
                               const NoDeduce<Vector3T<T>>& line) {
  Vector3T<T> dir;
  normalizeOrZero<T>(line, dir);
  return linePt + (pt - linePt).dot(dir) * dir;
}

/// Intersection of segment pt1→pt2 with the plane n·x + d = 0; false when |(pt2−pt1)·n| < 1e-5
/// or the parameter lies outside [−1e-5, 1+1e-5].
template <class T>
bool intersectSegmentPlane(const NoDeduce<Vector3T<T>>& pt1, const NoDeduce<Vector3T<T>>& pt2,
                           const NoDeduce<Vector3T<T>>& n, const NoDeduce<T>& d,
                           Vector3T<T>& inter) {
  using std::abs;
  const Vector3T<T> vec = pt2 - pt1;
  const T dotprod = vec.dot(n);
  if (abs(dotprod) < 1e-5) return false;
  const T t = (-d - n.dot(pt1)) / dotprod;
  if (t < -1e-5 || t > 1.0 + 1e-5) return false;
  inter = pt1 + t * vec;
  return true;
}

/// The unconstrained tangent-point pair of WrapCylinder step 5 and WrapSphere step 3: the pair
/// (r1, r2) among (r1a|r1b, r2a|r2b) whose directions from the centres c1, c2 have the largest
/// dot product (ties resolved in OpenSim's order: aa, ab, ba, bb).
template <class T>
void selectShortestPair(const NoDeduce<Vector3T<T>>& c1, const NoDeduce<Vector3T<T>>& c2,
                        const NoDeduce<Vector3T<T>>& r1a, const NoDeduce<Vector3T<T>>& r1b,
                        const NoDeduce<Vector3T<T>>& r2a, const NoDeduce<Vector3T<T>>& r2b,
                        Vector3T<T>& r1, Vector3T<T>& r2) {
  const Vector3T<T> u1a = unitOrZero(r1a - c1), u1b = unitOrZero(r1b - c1);
  const Vector3T<T> u2a = unitOrZero(r2a - c2), u2b = unitOrZero(r2b - c2);
  const T daa = u1a.dot(u2a), dab = u1a.dot(u2b), dba = u1b.dot(u2a), dbb = u1b.dot(u2b);
  if (daa > dab && daa > dba && daa > dbb) {
    r1 = r1a;
    r2 = r2a;
  } else if (dab > dba && dab > dbb) {
    r1 = r1a;
    r2 = r2b;
  } else if (dba > dbb) {
    r1 = r1b;
    r2 = r2a;
  } else {
    r1 = r1b;
    r2 = r2b;
  }
}

}  // namespace wrapmath
}  // namespace musco

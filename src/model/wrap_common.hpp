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
#include <Eigen/Dense>
#include <string>

namespace musco {

enum class WrapCode : int { noWrap = 0, insideRadius = 1, wrapped = 2, mandatoryWrap = 3 };

struct WrapResult {
  WrapCode code = WrapCode::noWrap;
  Eigen::Vector3d r1 = Eigen::Vector3d::Zero();  ///< first tangent point, in W
  Eigen::Vector3d r2 = Eigen::Vector3d::Zero();  ///< second tangent point, in W
  double arc = 0.0;                              ///< length of the surface path r1 → r2
  bool hasSurface = false;  ///< OpenSim's "wrap_pts non-empty": the pair is inserted
};

struct WrapQuadrant {
  bool constrained = false;
  int axis = 0;  ///< 0, 1, 2 for x, y, z
  int sign = 1;  ///< +1 or −1
  bool onActiveSide(const Eigen::Vector3d& v) const { return (v[axis] >= 0.0 ? 1 : -1) == sign; }
};

/// Parses OpenSim's `quadrant` strings ("x", "+x", "-X", …, "all", "Unassigned"). Throws
/// InputError naming `file` and `element` for anything else.
WrapQuadrant parseWrapQuadrant(const std::string& text, const std::string& file,
                               const std::string& element);

namespace wrapmath {

/// SimmMacros DSIGN: +1 for v ≥ 0, −1 otherwise (also −1 for NaN).
inline int dsign(double v) { return v >= 0.0 ? 1 : -1; }

/// v/|v|, or 0 when |v| < 2.2e-16; returns |v|.
double normalizeOrZero(const Eigen::Vector3d& v, Eigen::Vector3d& out);
inline Eigen::Vector3d unitOrZero(const Eigen::Vector3d& v) {
  Eigen::Vector3d u;
  normalizeOrZero(v, u);
  return u;
}

/// Closest points of the infinite lines p1→p2 and p3→p4: pInt1 = p1 + s(p2−p1),
/// pInt2 = p3 + t(p4−p3). Parallel lines (|û1×û2|² ≤ 2e-13): s = t = NaN, points NaN, false.
bool intersectLines(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, const Eigen::Vector3d& p3,
                    const Eigen::Vector3d& p4, Eigen::Vector3d& pInt1, double& s,
                    Eigen::Vector3d& pInt2, double& t);

/// Foot of `pt` on the line through `linePt` with direction `line` (normalized here; a zero
/// direction gives linePt).
Eigen::Vector3d closestPointOnLine(const Eigen::Vector3d& pt, const Eigen::Vector3d& linePt,
                                   const Eigen::Vector3d& line);

/// Intersection of segment pt1→pt2 with the plane n·x + d = 0; false when |(pt2−pt1)·n| < 1e-5
/// or the parameter lies outside [−1e-5, 1+1e-5].
bool intersectSegmentPlane(const Eigen::Vector3d& pt1, const Eigen::Vector3d& pt2,
                           const Eigen::Vector3d& n, double d, Eigen::Vector3d& inter);

/// The unconstrained tangent-point pair of WrapCylinder step 5 and WrapSphere step 3: the pair
/// (r1, r2) among (r1a|r1b, r2a|r2b) whose directions from the centres c1, c2 have the largest
/// dot product (ties resolved in OpenSim's order: aa, ab, ba, bb).
void selectShortestPair(const Eigen::Vector3d& c1, const Eigen::Vector3d& c2,
                        const Eigen::Vector3d& r1a, const Eigen::Vector3d& r1b,
                        const Eigen::Vector3d& r2a, const Eigen::Vector3d& r2b, Eigen::Vector3d& r1,
                        Eigen::Vector3d& r2);

}  // namespace wrapmath
}  // namespace musco

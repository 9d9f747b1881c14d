#pragma once
// OpenSim's WrapEllipsoid::wrapLine (opensim-algorithms.md §2.3;
// OpenSim/Simulation/Wrap/WrapEllipsoid.cpp), reproduced step for step. Ellipsoid centred at
// W's origin with semi-axes a = `dimensions` (m):  Σ (x_j / a_j)² = 1.
//
// Everything is first scaled by f = 3/(a_x + a_y + a_z). The segment must pierce the ellipsoid.
// A point c1 of the wrapping plane comes from the PathWrap `method` (hybrid: Frans axis point /
// fan of closest points / their blend; axial: Frans; midpoint: closest point to the chord
// midpoint); the plane is the one through P1, P2 and c1. In it, each tangent point r solves
//   v·r + v4 = 0,  Σ(r_j/a_j)² = 1,  n_r·r + δ = 0,  n_r·P + δ = 0   (n_r = 2r/a², δ free)
// by OpenSim's damped Gauss–Newton (SSQ ≤ 1e-8 or 50 iterations: loose, so reproduced exactly).
// The arc is the chord polygon through the ellipsoid points on rays from the plane's axis point
// a0, at equal angle steps, N = floor(|r1 − r2| / 1 mm) segments (≤ 499). The code is always
// mandatoryWrap.
#include <Eigen/Dense>
#include <string>

#include "model/wrap_common.hpp"

namespace musco {

/// The PathWrap `method`; only the ellipsoid uses it (§2.0).
enum class WrapMethod { hybrid, midpoint, axial };

/// Parses "hybrid", "midpoint", "axial" (OpenSim also accepts the first letter's capital and
/// all capitals: "Hybrid", "HYBRID", …). Throws InputError naming `file` and `element` otherwise.
WrapMethod parseWrapMethod(const std::string& text, const std::string& file,
                           const std::string& element);

/// P1, P2 in W (m); `dimensions` the semi-axes (m, > 0).
WrapResult wrapEllipsoid(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2,
                         const Eigen::Vector3d& dimensions, const WrapQuadrant& quadrant,
                         WrapMethod method);
/// The same for T = double or DualL (wrap_common.hpp).
template <class T>
WrapResultT<T> wrapEllipsoid(const Vector3T<T>& P1, const Vector3T<T>& P2,
                             const Eigen::Vector3d& dimensions, const WrapQuadrant& quadrant,
                             WrapMethod method);

namespace internal {

/// OpenSim's tangent-point stopping test: residual SSQ ≤ 1e-8 (scaled units).
constexpr double kEllipsoidTangentSsq = 1e-8;

/// wrapEllipsoid with another SSQ at which the tangent-point solve stops (tests use a tight one
/// to separate the geometry from OpenSim's loose tolerance).
WrapResult wrapEllipsoid(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2,
                         const Eigen::Vector3d& dimensions, const WrapQuadrant& quadrant,
                         WrapMethod method, double tangentSsqTolerance);
template <class T>
WrapResultT<T> wrapEllipsoid(const Vector3T<T>& P1, const Vector3T<T>& P2,
                             const Eigen::Vector3d& dimensions, const WrapQuadrant& quadrant,
                             WrapMethod method, double tangentSsqTolerance);

/// Closest point of the ellipsoid Σ(x_j/a_j)² = 1 to p (Graphics Gems IV, Hart: Newton on the
/// Lagrange parameter t with x_j = a_j² p_j / (t + a_j²), ≤ 64 iterations, |f| < 1e-9). With
/// specialCaseAxis = j ∈ {0,1,2}, or when some |p_j| ≤ 2e-13 (the axis whose two other semi-axes
/// sum least), the 2-D ellipse problem in the plane x_j = 0 is solved and x_j = 0.
Eigen::Vector3d closestPointOnEllipsoid(const Eigen::Vector3d& a, const Eigen::Vector3d& p,
                                        int specialCaseAxis = -1);
template <class T>
Vector3T<T> closestPointOnEllipsoid(const Eigen::Vector3d& a, const Vector3T<T>& p,
                                    int specialCaseAxis = -1);

}  // namespace internal
}  // namespace musco

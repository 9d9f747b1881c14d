#pragma once
// OpenSim's WrapTorus::wrapLine (opensim-algorithms.md §2.4;
// OpenSim/Simulation/Wrap/WrapTorus.cpp). Torus in W: centre circle of radius r_o in z = 0,
// tube radius r_i.
//
// The line point u* closest to the centre circle, d(u) = √((|w_xy(u)| − r_o)² + w_z(u)²) with
// w(u) = Pa + u(Pb − Pa), is found by a MINPACK-lmdif minimisation (ftol = xtol = 1e-4,
// ≤ 500 evaluations, step bound factor 0.2, u0 = 0) from Pa = P1 and from Pa = P2; the
// nearer result is kept (with a quadrant, one on the active side). At the circle point
// c = r_o·w_xy/|w_xy| a WrapCylinder of radius r_i, length 10000, quadrant "+x" and axes
// x = −ĉ, y = −ẑ, z = x × y is wrapped (§2.1): the path is kept on the hole side of the tube.
// The code is always `wrapped`; a cylinder that does not wrap leaves no surface and NaN tangent
// points (so the path never keeps it, as in OpenSim where they come from a NaN previous wrap).
#include <Eigen/Dense>
#include <functional>

#include "model/wrap_common.hpp"

namespace musco {

/// P1, P2 in W (m). singleWrap is passed to the cylinder (its tangency refinement).
WrapResult wrapTorus(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2, double innerRadius,
                     double outerRadius, const WrapQuadrant& quadrant, bool singleWrap);
/// The same for T = double or DualL (wrap_common.hpp).
template <class T>
WrapResultT<T> wrapTorus(const Vector3T<T>& P1, const Vector3T<T>& P2, double innerRadius,
                         double outerRadius, const WrapQuadrant& quadrant, bool singleWrap);

namespace internal {

/// MINPACK lmdif for one residual of one unknown (forward-difference derivative with
/// epsfcn = 0, mode 1 scaling); returns the final x. `evaluations` receives nfev.
double lmdif1(const std::function<double(double)>& f, double x, double ftol, double xtol,
              int maxfev, double stepFactor, int* evaluations = nullptr);
/// The same in T = double or DualL (every quantity of the iteration in T, so the result's
/// derivative is that of the computed minimiser).
template <class T>
T lmdif1(const std::function<T(const T&)>& f, T x, double ftol, double xtol, int maxfev,
         double stepFactor, int* evaluations = nullptr);

/// The lmdif result from Pa = `from` along the line toward `to`: the line point closest to the
/// circle of radius `radius` in z = 0.
Eigen::Vector3d torusClosestLinePoint(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                      double radius);
template <class T>
Vector3T<T> torusClosestLinePoint(const Vector3T<T>& from, const Vector3T<T>& to, double radius);

}  // namespace internal
}  // namespace musco

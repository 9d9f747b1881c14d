#pragma once
// OpenSim's WrapSphere::wrapLine (opensim-algorithms.md §2.2;
// OpenSim/Simulation/Wrap/WrapSphere.cpp). Sphere of radius R centred at W's origin.
//
// The segment P1P2 must pierce the sphere. In the plane through P1, P2 and the centre, with
// n = n̂((P1−P2)×P2), y_i = n̂(−P_i), a_i = asin(R/|P_i|), s_i = |P_i| cos a_i, the tangent
// candidates are r_i± = P_i + s_i (y_i cos a_i ∓ (n×y_i) sin a_i), and the arc is ℓ =
// R·acos(r̂1·r̂2). OpenSim bug reproduced: a far-side wrap gives ℓ = −R(2π − φ), a NEGATIVE arc. A
// segment through the centre gives NaN (OpenSim reuses a previous result that is NaN in practice,
// §1.3).
#include <Eigen/Dense>

#include "model/wrap_common.hpp"

namespace musco {

WrapResult wrapSphere(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2, double radius,
                      const WrapQuadrant& quadrant);
/// The same for T = double or DualL (wrap_common.hpp).
template <class T>
WrapResultT<T> wrapSphere(const Vector3T<T>& P1, const Vector3T<T>& P2, double radius,
                          const WrapQuadrant& quadrant);

}  // namespace musco

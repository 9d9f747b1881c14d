#pragma once
// OpenSim's WrapCylinder::wrapLine (opensim-algorithms.md §2.1;
// OpenSim/Simulation/Wrap/WrapCylinder.cpp), reproduced step for step so that lengths match
// OpenSim to 1e-6 m. The cylinder has radius R and length L, axis ẑ through W's origin.
//
// With a_i the axis foot of P_i and ρ_i = |P_i − a_i|, the planar tangent points are
//   r_i± = a_i + (R²/ρ_i) ê_i ± √(R² − R⁴/ρ_i²) (ẑ × ê_i),
// a pair is chosen (shortest, or by the quadrant table), slid along its generators into the plane
// through P1, P2 and an apex, and joined by the helix of length ℓ = √((Rθ)² + Δz²).
// Only paths with ≥ 2 wraps (singleWrap false) refine r1, r2 toward true tangency: r1 against
// the helix point w(1/N), then r2 against the point at 1 − 1/N rotated from the *adjusted* r1
// with the old θ and Δz (OpenSim's _make_spiral_path order; the spec's §2.1 step 12 samples
// both before adjusting). The result is not a geodesic: that is OpenSim's model, and the
// references contain it.
#include <Eigen/Dense>

#include "model/wrap_common.hpp"

namespace musco {

/// P1, P2 in W (m). Returns code and, for wrapped / mandatoryWrap, r1, r2 and arc.
WrapResult wrapCylinder(const Eigen::Vector3d& P1, const Eigen::Vector3d& P2, double radius,
                        double length, const WrapQuadrant& quadrant, bool singleWrap);
/// The same for T = double or DualL (wrap_common.hpp).
template <class T>
WrapResultT<T> wrapCylinder(const Vector3T<T>& P1, const Vector3T<T>& P2, double radius,
                            double length, const WrapQuadrant& quadrant, bool singleWrap);

}  // namespace musco

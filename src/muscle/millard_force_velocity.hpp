#pragma once
// OpenSim's ForceVelocityCurve f_V(ṽ) and ForceVelocityInverseCurve ṽ(f_V), ṽ = v_M/(l_opt v_max)
// with −1 the maximum shortening velocity (../shared/docs/millard-curves.md §5.2–5.3; OpenSim
// 4.5.1 Actuators/ForceVelocityCurve.cpp, ForceVelocityInverseCurve.cpp).
//
// Joints (x, y, slope):
//   J₀ = (−1, 0, k_C), J₁ = (−0.9, 0.05(k_NC + k_C), k_NC), J₂ = (0, 1, k_iso),
//   J₃ = (0.9, F_E − 0.05(k_NE + k_E), k_NE), J₄ = (1, F_E, k_E);
// corners J₀J₁, J₁J₂ with c_C = 0.1 + 0.8 κ_C and J₂J₃, J₃J₄ with c_E = 0.1 + 0.8 κ_E.
// f_V extrapolates as k_C(ṽ + 1) and F_E + k_E(ṽ − 1). The inverse swaps x and y in every
// control polygon: domain [0, F_E], extrapolation slopes 1/k_C through (0, −1) and 1/k_E through
// (F_E, 1).
#include "muscle/smooth_segmented_function.hpp"

namespace musco {

/// OpenSim's property names; defaults are the standalone ForceVelocityCurve's.
struct ForceVelocityParams {
  double concentricSlopeAtVmax = 0.0;                ///< k_C
  double concentricSlopeNearVmax = 0.25;             ///< k_NC
  double isometricSlope = 5.0;                       ///< k_iso
  double eccentricSlopeAtVmax = 0.0;                 ///< k_E
  double eccentricSlopeNearVmax = 0.15;              ///< k_NE
  double maxEccentricVelocityForceMultiplier = 1.4;  ///< F_E
  double concentricCurviness = 0.6;                  ///< κ_C
  double eccentricCurviness = 0.9;                   ///< κ_E
};

/// The standalone ForceVelocityInverseCurve's defaults (its at-vmax slopes must be > 0).
inline ForceVelocityParams defaultForceVelocityInverseParams() {
  ForceVelocityParams p;
  p.concentricSlopeAtVmax = 0.1;
  p.eccentricSlopeAtVmax = 0.1;
  return p;
}

/// Checks the parameters (musco::Error naming the parameter) and builds f_V.
SmoothSegmentedFunction makeForceVelocityCurve(const ForceVelocityParams& p);
/// Checks the parameters with the inverse curve's rules and builds f_V⁻¹.
SmoothSegmentedFunction makeForceVelocityInverseCurve(const ForceVelocityParams& p);

}  // namespace musco

#pragma once
// OpenSim's ActiveForceLengthCurve f_L(l̃_M), l̃_M = l_M/l_opt (../shared/docs/millard-curves.md
// §5.1; OpenSim 4.5.1 Actuators/ActiveForceLengthCurve.cpp).
//
// Joints (x, y, slope), with δ = 0.05, x_s = 1 − δ, y₁ = 1 − s(x_s − x₁):
//   J₀ = (x₀, y_low, 0), J₁ = ((x₀+x₁)/2, y₁/2, 1.25 y₁/(x₁−x₀)), J₂ = ((x₁+x_s)/2, (y₁+1)/2, s),
//   J₃ = (1, 1, 0), J₄ = ((1+δ+x₃)/2, ½, −1/((x₃−δ) − (1+δ))), J₅ = (x₃, y_low, 0);
// five corner segments with c = 0.9 (κ = 1); constant y_low outside [x₀, x₃].
#include "muscle/smooth_segmented_function.hpp"

namespace musco {

/// OpenSim's property names; defaults are the standalone curve's.
struct ActiveForceLengthParams {
  double minNormActiveFiberLength = 0.4441;  ///< x₀
  double transitionNormFiberLength = 0.73;   ///< x₁
  double maxNormActiveFiberLength = 1.8123;  ///< x₃
  double shallowAscendingSlope = 0.8616;     ///< s
  double minimumValue = 0.1;                 ///< y_low
};

/// Checks the parameters (musco::Error naming the parameter) and builds the curve.
SmoothSegmentedFunction makeActiveForceLengthCurve(const ActiveForceLengthParams& p);

}  // namespace musco

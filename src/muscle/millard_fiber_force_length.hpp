#pragma once
// OpenSim's FiberForceLengthCurve (passive fiber) f_PE(l̃_M), l̃_M = l_M/l_opt
// (../shared/docs/millard-curves.md §5.4; OpenSim 4.5.1 Actuators/FiberForceLengthCurve.cpp).
//
// x_z = 1 + e₀, x_i = 1 + e₁, Δ = min(0.1/k_iso, 0.1(x_i − x_z)), x_low = x_z + Δ,
// y_low = k_low Δ/2; corners (x_z, 0, 0)→(x_low, y_low, k_low)→(x_i, 1, k_iso) with c = 0.1+0.8κ;
// 0 left of x_z, 1 + k_iso(x − x_i) right of x_i.
// The optional triple (k_low, k_iso, κ) is all set or all empty; empty means
// k_iso = 2/(e₁ − e₀), k_low = 0.2, κ = 0.75.
#include <optional>

#include "muscle/smooth_segmented_function.hpp"

namespace musco {

/// OpenSim's property names and defaults.
struct FiberForceLengthParams {
  double strainAtZeroForce = 0.0;                 ///< e₀
  double strainAtOneNormForce = 0.7;              ///< e₁
  std::optional<double> stiffnessAtLowForce;      ///< k_low
  std::optional<double> stiffnessAtOneNormForce;  ///< k_iso
  std::optional<double> curviness;                ///< κ
};

/// Checks the parameters (musco::Error naming the parameter) and builds the curve.
SmoothSegmentedFunction makeFiberForceLengthCurve(const FiberForceLengthParams& p);

}  // namespace musco

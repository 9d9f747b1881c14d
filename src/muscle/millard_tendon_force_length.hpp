#pragma once
// OpenSim's TendonForceLengthCurve f_T(l̃_T), l̃_T = l_T/l_slack
// (../shared/docs/millard-curves.md §5.5; OpenSim 4.5.1 Actuators/TendonForceLengthCurve.cpp).
//
// x_iso = 1 + e, x_toe = x_iso + (f_toe − 1)/k, x_f = 1 + (x_toe − 1)/10, y_m = f_toe/2,
// x_m = x_iso + (y_m − 1)/k, k_m = y_m/(x_m − x_f), x_c = (x_f + x_m)/2, y_c = k_m(x_c − x_f);
// corners (1, 0, 0)→(x_c, y_c, k_m)→(x_toe, f_toe, k) with c = 0.1 + 0.8κ;
// 0 left of 1, f_toe + k(x − x_toe) right of x_toe (through (1 + e, 1)).
// The optional triple (k, f_toe, κ) is all set or all empty; empty means k = 1.375/e,
// f_toe = 2/3, κ = 0.5.
#include <optional>

#include "muscle/smooth_segmented_function.hpp"

namespace musco {

/// OpenSim's property names and defaults.
struct TendonForceLengthParams {
  double strainAtOneNormForce = 0.049;            ///< e
  std::optional<double> stiffnessAtOneNormForce;  ///< k
  std::optional<double> normForceAtToeEnd;        ///< f_toe
  std::optional<double> curviness;                ///< κ
};

/// Checks the parameters (musco::Error naming the parameter) and builds the curve.
SmoothSegmentedFunction makeTendonForceLengthCurve(const TendonForceLengthParams& p);

}  // namespace musco

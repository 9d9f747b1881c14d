#pragma once
// The curves a Millard2012EquilibriumMuscle actually evaluates, after the property rewrites of
// its extendFinalizeFromProperties (../shared/docs/millard-curves.md §6; OpenSim 4.5.1
// Actuators/Millard2012EquilibriumMuscle.cpp).
//
// Damped (fiber_damping ≥ 0.001) or rigid-tendon model: f_L minimum_value → 0 and both f_V
//   at-vmax slopes → 0 (when positive).
// Elastic tendon without damping: minimum_value ← max(minimum_value, 0.1), k_C ← max(k_C,
//   0.5 k_NC), k_E ← max(k_E, 0.5 k_NE), and minimum_activation must be ≥ 0.01.
// Always: the internal f_V⁻¹ uses the f_V parameters with at-vmax slopes 0.5 k_NC and 0.5 k_NE.
// Curve arguments: f_L, f_PE at l_M/l_opt; f_V at v_M/(l_opt v_max); f_T at l_T/l_slack.
#include "io/model_spec.hpp"
#include "muscle/millard_active_force_length.hpp"
#include "muscle/millard_fiber_force_length.hpp"
#include "muscle/millard_force_velocity.hpp"
#include "muscle/millard_tendon_force_length.hpp"

namespace musco {

/// The parameters of every curve as the muscle uses them.
struct MillardMuscleCurveParams {
  bool damped = true;  ///< false only for an elastic tendon with fiber_damping < 0.001
  ActiveForceLengthParams activeForceLength;
  ForceVelocityParams forceVelocity;
  ForceVelocityParams forceVelocityInverse;
  FiberForceLengthParams fiberForceLength;
  TendonForceLengthParams tendonForceLength;
};

/// Applies the rewrites above to the file's properties (musco::InputError naming the muscle if
/// minimum_activation is too small for the undamped model).
MillardMuscleCurveParams calcMillardMuscleCurveParams(const MuscleSpec& muscle);

/// The five curves, built once.
struct MillardMuscleCurves {
  explicit MillardMuscleCurves(const MuscleSpec& muscle);
  explicit MillardMuscleCurves(const MillardMuscleCurveParams& params);

  bool damped;
  SmoothSegmentedFunction activeForceLength;
  SmoothSegmentedFunction forceVelocity;
  SmoothSegmentedFunction forceVelocityInverse;
  SmoothSegmentedFunction fiberForceLength;
  SmoothSegmentedFunction tendonForceLength;
};

}  // namespace musco

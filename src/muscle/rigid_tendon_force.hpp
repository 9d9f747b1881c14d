#pragma once
// The muscle force per unit activation that OpenSim's StaticOptimization multiplies its design
// variable by: F̂ = calcInextensibleTendonActiveFiberForce(a = 1), along the tendon, in N
// (../shared/docs/opensim-algorithms.md §5.4; OpenSim 4.5.1 Actuators/Thelen2003Muscle.cpp,
// Millard2012EquilibriumMuscle.cpp, MuscleFixedWidthPennationModel.cpp,
// DeGrooteFregly2016Muscle.cpp).
//
// Fixed-width pennation, rigid tendon (l_T = l_Ts, v_T = 0):
//   h = l_o sin α_o,  l_min = h/sin α_max (α_max > SignificantReal) else 0.01 l_o,
//   l_f = √(h² + (L_MT − l_Ts)²) if L_MT − l_Ts ≥ l_min cos α_max, else l_min,
//   φ(l) = min(asin(h/l), α_max) for l > l_min, α_max for l ≤ l_min, 0 when α_o ≤ ε,
//   v_f = L̇_MT cos φ(l_f),  ṽ = v_f/(l_o v_max),  l̃ = l_f/l_o.
// Thelen2003:  F̂ = 0 if l_f ≤ l_min, else F_max f_L(max(l_min, l_f)/l_o) f_V cos φ(l_f), f_V from
//   inverting the velocity law (thelen_curves.hpp).
// Millard2012: F̂ = 0 if l_f ≤ max(SignificantReal, x₀ l_o, l_min) or v_f is NaN, else
//   F_max f_L(l̃) f_V(ṽ) cos φ(l̃) — OpenSim passes the normalized length l̃ to φ as if it were in
//   metres (reproduced); damping and passive force excluded; curves after the muscle's
//   rewrites (millard_muscle_curves.hpp).
// DeGrooteFregly2016: l_M = √((L_MT − l_Ts)² + h²), v_M = L̇_MT (L_MT − l_Ts)/l_M,
//   F̂ = F_max f_L(l_M/l_o) f_V(v_M/(l_o v_max)) along the fiber (no cos φ, as OpenSim).
#include <optional>

#include "io/model_spec.hpp"
#include "muscle/millard_muscle_curves.hpp"
#include "muscle/thelen_curves.hpp"

namespace musco {

/// MuscleFixedWidthPennationModel with a rigid tendon.
struct RigidTendonPennation {
  RigidTendonPennation(double optimalFiberLength, double pennationAngleAtOptimal,
                       double maximumPennationAngle);
  double calcFiberLength(double fiberLengthAlongTendon) const;
  double calcPennationAngle(double fiberLength) const;

  double optimalPennationAngle, maximumPennationAngle;
  double height;                         ///< h = l_o sin α_o
  double minimumFiberLength;             ///< l_min
  double minimumFiberLengthAlongTendon;  ///< l_min cos α_max
};

class RigidTendonActiveForce {
 public:
  /// Builds the curves once; musco::InputError naming the muscle for bad curve parameters.
  explicit RigidTendonActiveForce(const MuscleSpec& muscle);

  /// F̂ (N) at path length L_MT (m) and lengthening speed L̇_MT (m/s). Does not allocate.
  double calcActiveForceAtFullActivation(double lengthMT, double speedMT) const;

  const RigidTendonPennation& getPennation() const { return pennation_; }
  /// Millard only: max(SignificantReal, x₀ l_o, l_min); l_min otherwise.
  double getMinimumFiberLength() const { return minimumFiberLength_; }

 private:
  double calcThelen(double lengthMT, double speedMT) const;
  double calcMillard(double lengthMT, double speedMT) const;
  double calcDeGrooteFregly(double lengthMT, double speedMT) const;

  MuscleSpec::Type type_;
  double maxIsometricForce_, optimalFiberLength_, tendonSlackLength_, maxContractionVelocity_;
  RigidTendonPennation pennation_;
  double minimumFiberLength_;
  ThelenSpec thelen_;
  std::optional<MillardMuscleCurves> millard_;
  double dgfWidthScale_ = 1.0;
};

}  // namespace musco

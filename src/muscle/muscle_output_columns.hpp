#pragma once
// The per-muscle quantities of the `--outputs` tables (`musco inverse`, `musco track`), in
// column order: `/forceset/<m>|<name>` with tendon force (N), fiber length (m), normalised
// fiber length, fiber velocity (m/s), pennation angle (rad), active and passive fiber force
// along the tendon (N).
#include <array>

#include "muscle/degroote_fregly_muscle.hpp"

namespace musco {

inline constexpr std::array<const char*, 7> kMuscleOutputNames = {
    "tendon_force",
    "fiber_length",
    "normalized_fiber_length",
    "fiber_velocity",
    "pennation_angle",
    "active_fiber_force_along_tendon",
    "passive_fiber_force_along_tendon"};

/// The outputs at (lMT, vMT) of a muscle with activation a and, for a compliant tendon
/// (normTendonForce ≥ 0), its state F̃T and derivative ζ; a rigid tendon ignores both.
inline std::array<double, kMuscleOutputNames.size()> calcMuscleOutputColumns(
    const DeGrooteFregly2016Muscle& muscle, double lMT, double vMT, double activation,
    double normTendonForce, double tendonForceDerivative, bool compliant) {
  const DeGrooteFregly2016Outputs o =
      compliant ? muscle.calcOutputs(lMT, vMT, activation, normTendonForce, tendonForceDerivative)
                : muscle.calcRigidTendonOutputs(lMT, vMT, activation);
  return {o.tendonForce,
          o.fiberLength,
          o.normFiberLength,
          o.fiberVelocity,
          o.pennationAngle,
          o.activeFiberForceAlongTendon,
          o.passiveFiberForceAlongTendon};
}

}  // namespace musco

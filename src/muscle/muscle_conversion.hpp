#pragma once
// MuscleSpec (any OpenSim muscle type, as read from the .osim with OpenSim's defaults applied)
// → DeGrooteFregly2016Parameters, as OpenSim Moco's
// DeGrooteFregly2016Muscle::replaceMuscles does (../shared/docs/muscle-model.md §Converting):
//   common: name, appliesForce, min/max control, Fmax, lopt, lTs, α_opt, vmax,
//           ignore_tendon_compliance, ignore_activation_dynamics;
//   Millard2012Equilibrium: default_activation, τa, τd, fiber_damping,
//           FiberForceLengthCurve.strain_at_one_norm_force → e0,
//           TendonForceLengthCurve.strain_at_one_norm_force → εT0;
//   Thelen2003: default_activation, τa, τd, fiber_damping = 0, FmaxMuscleStrain → e0,
//           FmaxTendonStrain → εT0;
//   DeGrooteFregly2016: every property as is.
// Converted Millard/Thelen muscles keep DeGrooteFregly2016's defaults for the rest (width
// scale 1, smoothing b = 0.1, passive force on, explicit tendon mode). The geometry path is
// not part of the parameters (model/ owns it). The overrides are the command line's options
// and apply after conversion.
#include <optional>

#include "io/model_spec.hpp"
#include "muscle/degroote_fregly_parameters.hpp"

namespace musco {

struct DeGrooteFregly2016Overrides {
  std::optional<double> activeForceWidthScale;
  std::optional<double> fiberDamping;
  std::optional<bool> ignorePassiveFiberForce;
  std::optional<bool> ignoreTendonCompliance;  ///< true: rigid, false: compliant
  std::optional<TendonDynamicsMode> tendonDynamicsMode;
};

DeGrooteFregly2016Parameters convertToDeGrooteFregly2016(
    const MuscleSpec& muscle, const DeGrooteFregly2016Overrides& overrides = {});

}  // namespace musco

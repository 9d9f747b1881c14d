#include "muscle/muscle_conversion.hpp"

#include "common/error.hpp"

namespace musco {

DeGrooteFregly2016Parameters convertToDeGrooteFregly2016(
    const MuscleSpec& m, const DeGrooteFregly2016Overrides& overrides) {
  DeGrooteFregly2016Parameters p;
  p.name = m.name;
  p.appliesForce = m.appliesForce;
  p.minControl = m.minControl;
  p.maxControl = m.maxControl;
  p.maxIsometricForce = m.maxIsometricForce;
  p.optimalFiberLength = m.optimalFiberLength;
  p.tendonSlackLength = m.tendonSlackLength;
  p.pennationAngleAtOptimal = m.pennationAngleAtOptimal;
  p.maxContractionVelocity = m.maxContractionVelocity;
  p.ignoreTendonCompliance = m.ignoreTendonCompliance;
  p.ignoreActivationDynamics = m.ignoreActivationDynamics;
  p.defaultActivation = m.defaultActivation;
  p.activationTimeConstant = m.activationTimeConstant;
  p.deactivationTimeConstant = m.deactivationTimeConstant;

  switch (m.type) {
    case MuscleSpec::Type::Millard2012Equilibrium:
      p.fiberDamping = m.fiberDamping;
      p.passiveFiberStrainAtOneNormForce = m.millard.fiberStrainAtOneNormForce;
      p.tendonStrainAtOneNormForce = m.millard.tendonStrainAtOneNormForce;
      break;
    case MuscleSpec::Type::Thelen2003:
      p.fiberDamping = 0.0;  // Thelen2003Muscle has no fiber damping
      p.passiveFiberStrainAtOneNormForce = m.thelen.fmaxMuscleStrain;
      p.tendonStrainAtOneNormForce = m.thelen.fmaxTendonStrain;
      break;
    case MuscleSpec::Type::DeGrooteFregly2016: {
      const DeGrooteFreglySpec& d = m.degroote;
      p.fiberDamping = m.fiberDamping;
      p.passiveFiberStrainAtOneNormForce = d.passiveFiberStrainAtOneNormForce;
      p.tendonStrainAtOneNormForce = d.tendonStrainAtOneNormForce;
      p.activeForceWidthScale = d.activeForceWidthScale;
      p.activationDynamicsSmoothing = d.activationDynamicsSmoothing;
      p.ignorePassiveFiberForce = d.ignorePassiveFiberForce;
      if (d.tendonComplianceDynamicsMode == "explicit")
        p.tendonDynamicsMode = TendonDynamicsMode::Explicit;
      else if (d.tendonComplianceDynamicsMode == "implicit")
        p.tendonDynamicsMode = TendonDynamicsMode::Implicit;
      else
        throw InputError("muscle '" + m.name + "': tendon_compliance_dynamics_mode must be " +
                         "'explicit' or 'implicit' (got '" + d.tendonComplianceDynamicsMode + "')");
      break;
    }
  }

  if (overrides.activeForceWidthScale) p.activeForceWidthScale = *overrides.activeForceWidthScale;
  if (overrides.fiberDamping) p.fiberDamping = *overrides.fiberDamping;
  if (overrides.ignorePassiveFiberForce)
    p.ignorePassiveFiberForce = *overrides.ignorePassiveFiberForce;
  if (overrides.ignoreTendonCompliance)
    p.ignoreTendonCompliance = *overrides.ignoreTendonCompliance;
  if (overrides.tendonDynamicsMode) p.tendonDynamicsMode = *overrides.tendonDynamicsMode;
  return p;
}

}  // namespace musco

#include "muscle/millard_muscle_curves.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"

namespace musco {

MillardMuscleCurveParams calcMillardMuscleCurveParams(const MuscleSpec& muscle) {
  const MillardCurvesSpec& m = muscle.millard;
  MillardMuscleCurveParams p;
  p.activeForceLength = {m.minNormActiveFiberLength, m.transitionNormFiberLength,
                         m.maxNormActiveFiberLength, m.shallowAscendingSlope, m.minimumValue};
  p.forceVelocity = {m.concentricSlopeAtVmax,  m.concentricSlopeNearVmax,
                     m.isometricSlope,         m.eccentricSlopeAtVmax,
                     m.eccentricSlopeNearVmax, m.maxEccentricVelocityForceMultiplier,
                     m.concentricCurviness,    m.eccentricCurviness};
  p.fiberForceLength = {m.fiberStrainAtZeroForce, m.fiberStrainAtOneNormForce,
                        m.fiberStiffnessAtLowForce, m.fiberStiffnessAtOneNormForce,
                        m.fiberCurviness};
  p.tendonForceLength = {m.tendonStrainAtOneNormForce, m.tendonStiffnessAtOneNormForce,
                         m.tendonNormForceAtToeEnd, m.tendonCurviness};

  const bool useDamping = muscle.fiberDamping >= 0.001;
  p.damped = useDamping || muscle.ignoreTendonCompliance;
  ForceVelocityParams& fv = p.forceVelocity;
  if (p.damped) {
    if (p.activeForceLength.minimumValue > 0.0) p.activeForceLength.minimumValue = 0.0;
    if (fv.concentricSlopeAtVmax > 0.0) fv.concentricSlopeAtVmax = 0.0;
    if (fv.eccentricSlopeAtVmax > 0.0) fv.eccentricSlopeAtVmax = 0.0;
  } else {
    p.activeForceLength.minimumValue = std::max(p.activeForceLength.minimumValue, 0.1);
    fv.concentricSlopeAtVmax = std::max(fv.concentricSlopeAtVmax, 0.5 * fv.concentricSlopeNearVmax);
    fv.eccentricSlopeAtVmax = std::max(fv.eccentricSlopeAtVmax, 0.5 * fv.eccentricSlopeNearVmax);
    if (!(muscle.minimumActivation >= 0.01))
      throw InputError(fmt::format(
          "Millard2012EquilibriumMuscle '{}': minimum_activation = {} must be >= 0.01 for an "
          "elastic tendon without fiber damping",
          muscle.name, muscle.minimumActivation));
  }
  p.forceVelocityInverse = fv;
  p.forceVelocityInverse.concentricSlopeAtVmax = 0.5 * fv.concentricSlopeNearVmax;
  p.forceVelocityInverse.eccentricSlopeAtVmax = 0.5 * fv.eccentricSlopeNearVmax;
  return p;
}

MillardMuscleCurves::MillardMuscleCurves(const MillardMuscleCurveParams& p)
    : damped(p.damped),
      activeForceLength(makeActiveForceLengthCurve(p.activeForceLength)),
      forceVelocity(makeForceVelocityCurve(p.forceVelocity)),
      forceVelocityInverse(makeForceVelocityInverseCurve(p.forceVelocityInverse)),
      fiberForceLength(makeFiberForceLengthCurve(p.fiberForceLength)),
      tendonForceLength(makeTendonForceLengthCurve(p.tendonForceLength)) {}

MillardMuscleCurves::MillardMuscleCurves(const MuscleSpec& muscle) try
    : MillardMuscleCurves(calcMillardMuscleCurveParams(muscle)) {
} catch (const InputError&) {
  throw;
} catch (const Error& e) {
  throw InputError(fmt::format("Millard2012EquilibriumMuscle '{}': {}", muscle.name, e.what()));
}

}  // namespace musco

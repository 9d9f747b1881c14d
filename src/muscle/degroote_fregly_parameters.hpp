#pragma once
// Parameters of one DeGrooteFregly2016 muscle, named and defaulted as OpenSim's
// DeGrooteFregly2016Muscle properties (../shared/docs/muscle-model.md). SI units: N, m, s, rad;
// the maximum contraction velocity is in optimal fiber lengths per second.
#include <string>

namespace musco {

/// How tendon compliance enters the dynamics (OpenSim's tendon_compliance_dynamics_mode).
/// Implicit: F̃T a state, ζ = dF̃T/dt a control-like variable, R = 0 a path constraint.
/// Explicit: dF̃T/dt computed from (a, F̃T) by inverting the force–velocity curve.
enum class TendonDynamicsMode { Explicit, Implicit };

struct DeGrooteFregly2016Parameters {
  std::string name;
  bool appliesForce = true;
  double minControl = 0.0, maxControl = 1.0;
  double maxIsometricForce = 1000.0;              ///< Fmax (N)
  double optimalFiberLength = 0.1;                ///< lopt (m)
  double tendonSlackLength = 0.2;                 ///< lTs (m)
  double pennationAngleAtOptimal = 0.0;           ///< α_opt (rad), in [0, π/2)
  double maxContractionVelocity = 10.0;           ///< vmax (lopt/s)
  double tendonStrainAtOneNormForce = 0.049;      ///< εT0
  double passiveFiberStrainAtOneNormForce = 0.6;  ///< e0
  double activeForceWidthScale = 1.0;             ///< w ≥ 1
  double fiberDamping = 0.0;                      ///< β (normalized force per normalized velocity)
  double activationTimeConstant = 0.015;          ///< τa (s)
  double deactivationTimeConstant = 0.060;        ///< τd (s)
  double activationDynamicsSmoothing = 0.1;       ///< b
  double defaultActivation = 0.5;
  bool ignorePassiveFiberForce = false;
  bool ignoreTendonCompliance = false;    ///< rigid tendon
  bool ignoreActivationDynamics = false;  ///< a = e
  TendonDynamicsMode tendonDynamicsMode = TendonDynamicsMode::Explicit;
};

}  // namespace musco

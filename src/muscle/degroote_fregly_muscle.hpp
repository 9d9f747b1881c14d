#pragma once
// DeGrooteFregly2016Muscle at one grid point with prescribed kinematics (De Groote et al. 2016,
// Ann Biomed Eng 44:2922; ../shared/docs/muscle-model.md, problem.md §1 items 3, 5, 7).
//
// Inputs at a point: musculotendon length lMT (m) and lengthening velocity vMT (m/s), known
// from the kinematics; activation a; normalized tendon force x = F̃T ∈ [0, 5]; its time
// derivative ζ = dF̃T/dt (1/s).
//
// Fiber kinematics (fixed-width pennation), compliant tendon:
//   l̃T = ln((x + c3)/c1)/kT + c2,  lT = lTs·l̃T            (rigid tendon: lT = lTs)
//   lM = √((lMT − lT)² + w_p²),  w_p = lopt·sin α_opt,  cos α = (lMT − lT)/lM,  l̃M = lM/lopt
//   ṽT = ζ / (df_T/dl̃T) = ζ / (kT·(x + c3)),  vT = lTs·ṽT (rigid: 0)
//   vM = (vMT − vT)·cos α,  ṽM = vM/(vmax·lopt)
// Fiber force along the tendon, normalized by Fmax:
//   F̃M∥ = (a·f_L(l̃M)·f_V(ṽM) + f_PE(l̃M) + β·ṽM)·cos α
// Implicit tendon (the equilibrium path constraint):   R(a, x, ζ) = x − F̃M∥ = 0   (−)
//   tendon force = Fmax·x (N).
// Rigid tendon: F_T(a) = Fmax·F̃M∥ = (dF_T/da)·a + F_T(0), affine in a, with
//   dF_T/da = Fmax·f_L·f_V·cos α, F_T(0) = Fmax·(f_PE + β·ṽM)·cos α   (N; kinematics only).
// Explicit tendon: solve a·f_L·f_V(ṽM) + f_PE + β·ṽM = x/cos α for ṽM (inverse f_V when β = 0
//   and a·f_L > 1e-3, safeguarded Newton–bisection on the monotone left side otherwise; ṽM
//   limited to [−kExplicitVelocityBound, kExplicitVelocityBound]), then
//   dx/dt = kT·(x + c3)·(vMT − vmax·lopt·ṽM/cos α)/lTs   (1/s).
// Initial equilibrium: R(a, x, 0) = 0 for x on [0, 5] by bisection to a bracket of 1e-10.
//
// Derivatives (exact, no finite differences, no allocation; forward-mode Dual2 in x for the
// length quantities, in (x, ζ) for the velocity terms, by hand in a since R is affine in a):
//   calcEquilibriumResidualWithPartials: gradient (3) and Hessian (3×3) of R with respect to
//     the variables (a, x, ζ) in that order; lMT, vMT are constants. ∂²R/∂a² = 0.
//   calcExplicitTendonDynamics: ∂(dx/dt)/∂a and ∂(dx/dt)/∂x (first derivatives only, by the
//     implicit function theorem on the fiber-velocity equation; zero through a bound-limited ṽM).
// Activation dynamics: getActivationDynamics() (activation_dynamics.hpp), this muscle's own
// τa, τd, b.
#include <Eigen/Core>

#include "muscle/activation_dynamics.hpp"
#include "muscle/degroote_fregly_curves.hpp"
#include "muscle/degroote_fregly_parameters.hpp"

namespace musco {

/// F_T(a) = slope·a + offset (N), rigid tendon.
struct RigidTendonForce {
  double slope;   ///< dF_T/da (N)
  double offset;  ///< F_T(0) (N)
};

/// dF̃T/dt in explicit tendon mode and its partial derivatives.
struct ExplicitTendonDynamics {
  double normTendonForceDerivative;  ///< dx/dt (1/s)
  double partialActivation;          ///< ∂(dx/dt)/∂a (1/s)
  double partialNormTendonForce;     ///< ∂(dx/dt)/∂x (1/s)
  double normFiberVelocity;          ///< the ṽM solved for
  bool velocityAtBound;              ///< ṽM was limited to ±kExplicitVelocityBound
};

/// Quantities users ask for at a point (reporting; not for the hot path).
struct DeGrooteFregly2016Outputs {
  double tendonLength;       ///< lT (m)
  double tendonVelocity;     ///< vT (m/s)
  double normTendonForce;    ///< x (−)
  double tendonForce;        ///< Fmax·x compliant, Fmax·F̃M∥ rigid (N)
  double fiberLength;        ///< lM (m)
  double normFiberLength;    ///< l̃M (−)
  double fiberVelocity;      ///< vM (m/s)
  double normFiberVelocity;  ///< ṽM (−)
  double pennationAngle;     ///< α (rad)
  double cosPennationAngle;
  double activeForceLengthMultiplier;          ///< f_L
  double forceVelocityMultiplier;              ///< f_V
  double passiveForceMultiplier;               ///< f_PE
  double activeFiberForceAlongTendon;          ///< Fmax·a·f_L·f_V·cos α (N)
  double passiveElasticFiberForceAlongTendon;  ///< Fmax·f_PE·cos α (N)
  double dampingFiberForceAlongTendon;         ///< Fmax·β·ṽM·cos α (N)
  double passiveFiberForceAlongTendon;         ///< elastic + damping, as OpenSim reports (N)
  double equilibriumResidual;                  ///< R (compliant; 0 for rigid)
};

class DeGrooteFregly2016Muscle {
 public:
  /// |ṽM| limit of the explicit-mode fiber velocity solve.
  static constexpr double kExplicitVelocityBound = 10.0;

  /// Validates the parameters (InputError naming the muscle) and precomputes constants.
  explicit DeGrooteFregly2016Muscle(const DeGrooteFregly2016Parameters& parameters);

  const DeGrooteFregly2016Parameters& getParameters() const { return p_; }
  const std::string& getName() const { return p_.name; }
  bool isTendonRigid() const { return p_.ignoreTendonCompliance; }
  bool ignoresActivationDynamics() const { return p_.ignoreActivationDynamics; }
  double getMinControl() const { return p_.minControl; }
  double getMaxControl() const { return p_.maxControl; }
  double getMaxIsometricForce() const { return p_.maxIsometricForce; }
  const ActivationDynamics& getActivationDynamics() const { return activation_; }
  const dgf::ActiveForceLengthCurve& getActiveForceLengthCurve() const { return active_; }
  const dgf::PassiveForceLengthCurve& getPassiveForceLengthCurve() const { return passive_; }
  const dgf::TendonForceLengthCurve& getTendonForceLengthCurve() const { return tendon_; }

  // --- compliant tendon, implicit mode -----------------------------------------------------
  /// R(a, x, ζ) (−).
  double calcEquilibriumResidual(double lMT, double vMT, double activation, double normTendonForce,
                                 double normTendonForceDerivative) const;
  /// R with gradient and Hessian in (a, x, ζ).
  void calcEquilibriumResidualWithPartials(double lMT, double vMT, double activation,
                                           double normTendonForce, double normTendonForceDerivative,
                                           double& residual, Eigen::Vector3d& gradient,
                                           Eigen::Matrix3d& hessian) const;
  /// Tendon force Fmax·x (N).
  double calcTendonForce(double normTendonForce) const {
    return p_.maxIsometricForce * normTendonForce;
  }
  /// x solving R(a, x, 0) = 0 on [0, 5] (bisection, bracket 1e-10). Throws Error when R has
  /// the same sign at both ends (e.g. the fiber shortens faster than f_V allows).
  double calcEquilibriumNormTendonForce(double lMT, double vMT, double activation) const;

  // --- rigid tendon ------------------------------------------------------------------------
  RigidTendonForce calcRigidTendonForceCoefficients(double lMT, double vMT) const;

  // --- compliant tendon, explicit mode -----------------------------------------------------
  ExplicitTendonDynamics calcExplicitTendonDynamics(double lMT, double vMT, double activation,
                                                    double normTendonForce) const;

  // --- reporting ---------------------------------------------------------------------------
  /// Compliant tendon at (a, x, ζ); ζ is the implicit variable or the explicit derivative.
  DeGrooteFregly2016Outputs calcOutputs(double lMT, double vMT, double activation,
                                        double normTendonForce,
                                        double normTendonForceDerivative) const;
  DeGrooteFregly2016Outputs calcRigidTendonOutputs(double lMT, double vMT, double activation) const;

 private:
  // Length-dependent quantities, functions of lT only (templated on double or Dual2<1> in x).
  template <class T>
  struct LengthState {
    T cosPennation, activeForceLength, passiveForce, fiberLength;
  };
  template <class T>
  LengthState<T> calcLengthState(double lMT, const T& tendonLength) const;
  // R = x − a·active − other: active = f_L·cos α·f_V(ṽM), other = (f_PE + β·ṽM)·cos α.
  template <class T>
  struct FiberForceTerms {
    T active, other;
  };
  template <class T>
  FiberForceTerms<T> calcFiberForceTerms(double vMT, const T& normTendonForce,
                                         const T& normTendonForceDerivative, const T& cosPennation,
                                         const T& activeAlongTendon,
                                         const T& passiveAlongTendon) const;
  double solveExplicitNormFiberVelocity(double activeScale, double target, bool& atBound) const;
  DeGrooteFregly2016Outputs fillOutputs(double lMT, double vMT, double activation,
                                        double tendonLength, double tendonVelocity,
                                        const LengthState<double>& s) const;

  DeGrooteFregly2016Parameters p_;
  ActivationDynamics activation_;
  dgf::ActiveForceLengthCurve active_;
  dgf::PassiveForceLengthCurve passive_;
  dgf::TendonForceLengthCurve tendon_;
  double fiberWidth_;           // w_p (m)
  double invMaxFiberVelocity_;  // 1/(vmax·lopt) (s/m)
};

}  // namespace musco

#pragma once
// DeGrooteFregly2016 residuals as functions of the muscle parameters a calibration estimates
// (issue 17; degroote_fregly_muscle.hpp for the model), with exact first and second
// derivatives in the variables and the parameters together:
//   θ = (λo, λs, kT):  lopt = λo·lopt₀,  lTs = λs·lTs₀,  kT the tendon stiffness
//                      (DeGrooteFregly's kT = ln((1 + c3)/c1)/εT0 = ln 6 / εT0, 36.6 at εT0 = 0.049)
// Compliant tendon, implicit mode, in y = (a, x, ζ, λo, λs, kT):
//   l̃T = ln((x + c3)/c1)/kT + c2,  lT = lTs·l̃T,  lM = √((lMT − lT)² + (lopt sin α_opt)²)
//   cos α = (lMT − lT)/lM,  l̃M = lM/lopt,  vT = lTs·ζ/(kT (x + c3)),
//   ṽM = (vMT − vT) cos α/(vmax lopt)
//   R = x − (a f_L(l̃M) f_V(ṽM) + f_PE(l̃M) + β ṽM) cos α
// Rigid tendon, in y = (a, λo, λs): lT = lTs, vT = 0, the same fiber quantities, and
//   F̃T = (a f_L f_V + f_PE + β ṽM) cos α           (tendon force Fmax·F̃T)
// Fiber length (fiber-length targets: ultrasound), compliant tendon, in y = (x, λo, λs, kT):
//   lM = √((lMT − lTs·l̃T(x))² + (lopt sin α_opt)²)                     (m)
// At θ = (1, 1, kT of the muscle) these are the muscle's own R, F̃T and lM. Forward-mode Dual2
// numbers (dual.hpp) give the gradient and the full Hessian (no finite differences). Not the
// hot path of `musco inverse`: 1 + 6 + 36 doubles per intermediate.
#include <Eigen/Core>

#include "muscle/degroote_fregly_muscle.hpp"

namespace musco {

struct MuscleParameterValues {
  double optimalFiberLengthScale = 1.0;  ///< λo
  double tendonSlackLengthScale = 1.0;   ///< λs
  double tendonStiffness = 35.0;         ///< kT
};

/// θ of the muscle as it is: (1, 1, its kT).
MuscleParameterValues nominalParameterValues(const DeGrooteFregly2016Muscle& muscle);

struct CompliantResidualPartials {
  double value = 0;
  Eigen::Matrix<double, 6, 1> gradient;  ///< in (a, x, ζ, λo, λs, kT)
  Eigen::Matrix<double, 6, 6> hessian;
};

struct RigidForcePartials {
  double value = 0;                      ///< F̃T (−)
  Eigen::Matrix<double, 3, 1> gradient;  ///< in (a, λo, λs)
  Eigen::Matrix<double, 3, 3> hessian;
};

struct FiberLengthPartials {
  double value = 0;                      ///< lM (m)
  Eigen::Matrix<double, 4, 1> gradient;  ///< in (x, λo, λs, kT)
  Eigen::Matrix<double, 4, 4> hessian;
};

CompliantResidualPartials calcEquilibriumResidualParameterPartials(
    const DeGrooteFregly2016Muscle& muscle, double lMT, double vMT, double activation,
    double normTendonForce, double normTendonForceDerivative, const MuscleParameterValues& theta);

RigidForcePartials calcRigidNormTendonForceParameterPartials(const DeGrooteFregly2016Muscle& muscle,
                                                             double lMT, double vMT,
                                                             double activation,
                                                             const MuscleParameterValues& theta);

FiberLengthPartials calcFiberLengthParameterPartials(const DeGrooteFregly2016Muscle& muscle,
                                                     double lMT, double normTendonForce,
                                                     const MuscleParameterValues& theta);

}  // namespace musco

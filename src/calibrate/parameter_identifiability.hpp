#pragma once
// How well the trials determine each estimated muscle parameter (docs/calibrate.md). At the
// solution, a relative change δ of parameter θ of muscle m at fixed activation changes its
// tendon force through the tendon equilibrium R(a, F̃T, ζ; θ) = 0 by
//   ΔF_T = −Fmax (∂R/∂θ)/(∂R/∂F̃T) θ₀ δ                 (θ₀ = 1 for λo, λs; kT₀ for kT)
// and the balanced joints see r_m ΔF_T (r_m: the moment arms over the balanced coordinates).
// The data see θ through these joint moments: stacking, for every grid point k of every trial
// and balanced coordinate e, the rows J_(k,e),p = r_em(k) ΔF_T,m / δ_p gives the sensitivity
// (Fisher) matrix G = JᵀJ / n_rows (N·m)². Per parameter:
//   force sensitivity        S_F = RMS_k |Fmax (∂R/∂θ)/(∂R/∂F̃T) θ₀|       N per unit δ
//   moment arm               ρ   = RMS_k ‖r_m(k)‖                            m
//   moment sensitivity       S_τ = √G_pp                                     N·m per unit δ
//   conditional sensitivity  S_c = 1/√((G⁻¹)_pp)                             N·m per unit δ
// A trial's fiber-length targets add rows for their muscles, in the same units through
// kFiberLengthToMoment: J_(k,m),p = c ∂lM_m/∂θ_p θ₀ / lopt₀,m (c N·m per optimal fiber length).
// S_c is what is left of S_τ once every other estimated parameter may move to mimic this one
// (the other muscles crossing the same joints, and the muscle's own other parameters: λo and
// λs both set the fiber length). A parameter is identifiable when S_c ≥ kMinConditionalSensitivity.
// Otherwise the reason is "activation-limited" when S_F / Fmax < kMinForceFraction (the muscle is
// too little active, or off its force-length plateau, for its force to depend on θ), else
// "moment-arm-limited" (its force does depend on θ, but what it adds to the joint moments other
// parameters can reproduce, or its moment arms are small).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibrate/calibration_problem.hpp"

namespace musco {

struct ParameterIdentifiability {
  double peakActivation = 0;          ///< max a over the trials
  double forceSensitivity = 0;        ///< S_F (N)
  double momentArm = 0;               ///< ρ (m)
  double momentSensitivity = 0;       ///< S_τ (N·m)
  double conditionalSensitivity = 0;  ///< S_c (N·m)
  bool identifiable = false;
  std::string reason;  ///< "" when identifiable, "activation-limited" or "moment-arm-limited"
};

/// N·m per unit relative change: a 2 % change then moves the joint moments by ≥ 5e-3 N·m RMS
/// after the other parameters adapt. Set on the synthetic gait10dof18musc recovery
/// (tests/calibrate, docs/calibrate.md): every parameter above it was recovered within 1.6 %,
/// the two below it (bifemsh_r's, S_c 0.14–0.16) were 10–12 % off.
constexpr double kMinConditionalSensitivity = 0.25;
constexpr double kMinForceFraction = 0.02;  ///< S_F / Fmax
/// c: a fiber-length change of 1e-3 optimal fiber lengths (what a 2 % change of a parameter
/// with sensitivity 0.05 gives) counts as much as the moment threshold's 5e-3 N·m.
constexpr double kFiberLengthToMoment = 5.0;

/// One entry per CalibrationProblem::getParameters() entry, at a calibration trajectory.
std::vector<ParameterIdentifiability> assessIdentifiability(const CalibrationProblem& problem,
                                                            const Eigen::MatrixXd& trajectory);

}  // namespace musco

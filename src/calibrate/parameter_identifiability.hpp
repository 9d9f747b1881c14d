#pragma once
// How well the trials determine each estimated muscle parameter (docs/calibrate.md). At the
// solution, a relative change δ of parameter θ of muscle m at fixed activation changes its
// tendon force through the tendon equilibrium R(a, F̃T, ζ; θ) = 0 by
//   ΔF_T = −Fmax (∂R/∂θ)/(∂R/∂F̃T) θ₀ δ                 (θ₀ = 1 for λo, λs; kT₀ for kT)
// and the balanced joints see r_m ΔF_T (r_m: the moment arms over the balanced coordinates).
// Per parameter, over every grid point of every trial (RMS):
//   force sensitivity   S_F = RMS |Fmax (∂R/∂θ)/(∂R/∂F̃T) θ₀|       N per unit δ
//   moment arm          ρ   = RMS ‖r_m‖                                m
//   moment sensitivity  S_τ = RMS ‖r_m‖ |Fmax (∂R/∂θ)/(∂R/∂F̃T) θ₀|   N·m per unit δ
// A parameter that moves no joint moment cannot be told from the data: identifiable when
// S_τ ≥ kMinMomentSensitivity. Otherwise the reason is the smaller factor, each against its
// scale: "activation-limited" when S_F / Fmax < kMinForceFraction (the muscle is too little
// active, or off its force-length plateau, for its force to depend on θ), else
// "moment-arm-limited" (its force changes but reaches the joints through small moment arms).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibrate/calibration_problem.hpp"

namespace musco {

struct ParameterIdentifiability {
  double peakActivation = 0;     ///< max a over the trials
  double forceSensitivity = 0;   ///< S_F (N)
  double momentArm = 0;          ///< ρ (m)
  double momentSensitivity = 0;  ///< S_τ (N·m)
  bool identifiable = false;
  std::string reason;  ///< "" when identifiable, "activation-limited" or "moment-arm-limited"
};

constexpr double kMinMomentSensitivity = 1.0;  ///< N·m per unit relative change
constexpr double kMinForceFraction = 0.02;     ///< S_F / Fmax

/// One entry per CalibrationProblem::getParameters() entry, at a calibration trajectory.
std::vector<ParameterIdentifiability> assessIdentifiability(const CalibrationProblem& problem,
                                                            const Eigen::MatrixXd& trajectory);

}  // namespace musco

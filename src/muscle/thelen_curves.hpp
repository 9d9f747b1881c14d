#pragma once
// Thelen2003Muscle's active force–length and force–velocity, as OpenSim's static optimization
// evaluates them (../shared/docs/opensim-algorithms.md §5.4; OpenSim 4.5.1
// Actuators/Thelen2003Muscle.cpp, calcfal, calcdlceN, calcfvInv; Thelen 2003, J Biomech Eng
// 125:70).
//
// Active force–length: f_L(l̃) = exp(−(l̃ − 1)²/γ), γ = KshapeActive.
// Velocity law (normalized fiber velocity ṽ = v/(l_opt v_max) as a function of the normalized
// fiber force F, activation a, A = a f_L): for 0 < F < θ A F_len (θ = 0.95),
//   g(F) = (0.25 + 0.75a)(F − A)/b,  b = A + F/A_f           (F ≤ A, concentric)
//                                    b = (2 + 2/A_f)(A F_len − F)/(F_len − 1)   (eccentric),
// and outside that range g continues linearly from F₀ = 0 or F₀ = θ A F_len with slope g′(F₀).
// Inversion: Newton on g(F) = ṽ from F = A (f_V = 1) until |g(F) − ṽ| < tol (1e-6) in at most
// 100 iterations; f_V = max(0, F/A).
namespace musco {

struct ThelenForceVelocityParams {
  double af = 0.25;               ///< A_f
  double flen = 1.4;              ///< F_len
  double linearThreshold = 0.95;  ///< θ (fv_linear_extrap_threshold)
};

/// f_L, df_L/dl̃.
struct ThelenValueSlope {
  double value = 0.0;
  double slope = 0.0;
};

ThelenValueSlope calcThelenActiveForceLength(double normFiberLength, double kShapeActive);

/// g(F) and dg/dF for activation a and active force–length multiplier fL (a·fL > 0).
ThelenValueSlope calcThelenNormFiberVelocity(double activation, double fL, double normFiberForce,
                                             const ThelenForceVelocityParams& p);

/// f_V with g(a f_L f_V) = ṽ, by OpenSim's Newton iteration; musco::Error if it does not
/// converge.
double calcThelenForceVelocityInverse(double activation, double fL, double normFiberVelocity,
                                      const ThelenForceVelocityParams& p, double tolerance = 1e-6,
                                      int maxIterations = 100);

}  // namespace musco

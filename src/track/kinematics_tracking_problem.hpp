#pragma once
// The inverse problem of an InverseCase solved with real dynamics (issue 12 acceptance: "the
// inverse problem solved as a full-dynamics problem with the kinematics tracked tightly gives
// the prescribed-kinematics solution back"), and MocoTrack's problem (`musco track`, issue 13):
// the same model, muscles, actuators, external loads, window and grid, but q, u are states
// (dynamics/musculoskeletal_problem.hpp) and the kinematics q_ref(t), u_ref(t) (the inverse
// case's splines of its filtered kinematics) are tracked:
//   min  costs
//        + W_q Σ_i w_q,i (q_i − q_ref,i(t))² + W_u Σ_i w_u,i (u_i − u_ref,i(t))²
//                                          (one goal, state_tracking, as MocoStateTrackingGoal)
//   s.t. the full dynamics, bounds, and optionally |q_i − q_ref,i(t_k)| ≤ ε at every grid point
//        (ocp/constraints/state_deviation_constraint), the tracking's tight limit W_q → ∞.
// Costs::Inverse: the inverse's Σ_m w_e e_m² + Σ_a w_a x_a² + w_ζ Σ_m ζ_m² and a_m(t0) = e_m(t0);
// Costs::ControlEffort: MocoTrack's w_c Σ_controls x² (MocoControlGoal, every control: reserves
// and excitations), plus w_a Σ_m a_m² and w_ζ Σ_m ζ_m² when asked.
// Every term is integrated with the transcription's quadrature weights. With W_q, W_u → ∞ and
// the inverse's costs the solution tends to the prescribed-kinematics one (the multibody
// equations with q, u, u̇ of the splines are the inverse's force balance); the difference left
// at finite weights is the tracking error times the weights, and the collocation of q, u
// (Hermite–Simpson on the splines: O(h⁴)).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "dynamics/musculoskeletal_problem.hpp"
#include "ocp/ocp_problem.hpp"
#include "transcription/transcription.hpp"

namespace musco {

struct InverseCase;

struct KinematicsTrackingOptions {
  bool implicit = false;
  enum class Costs { Inverse, ControlEffort };
  Costs costs = Costs::Inverse;
  double controlWeight = 1e-3;  ///< w_c (Costs::ControlEffort; MocoTrack's default)
  double activationWeight = 0;  ///< w_a (Costs::ControlEffort); 0: no activation term
  /// w_ζ (Costs::ControlEffort): w_ζ Σ_m ζ_m² for the compliant tendons (MocoInverse's
  /// implicit-derivative term; MocoTrack has none: 0).
  double implicitDerivativeWeight = 0;
  double valueWeight = 1e4;  ///< W_q (per rad² or m²)
  double speedWeight = 1e2;  ///< W_u (per (rad/s)² or (m/s)²); 0: speeds not tracked
  /// w_q,i and w_u,i per independent coordinate (empty: 1 each).
  std::vector<double> valueWeights, speedWeights;
  /// ≥ 0: also |q_i − q_ref,i(t_k)| ≤ this at every grid point (rad or m), a path constraint:
  /// the tracking's tight limit, W_q → ∞ (problem.md §2).
  double valueTolerance = -1;
  /// Omitted: for Ipopt's exact mode without Simbody's second differences (hessian =
  /// "exact-analytic"); with q pinned by valueTolerance the reduced Hessian stays exact.
  DifferencedCurvature curvature = DifferencedCurvature::Differenced;
  /// The guess: q, u (and υ) from the splines, and the muscles and actuators from the inverse
  /// trajectory (Inverse) or from their bounds' midpoints (Reference: MocoTrack's
  /// apply_tracked_states_to_guess); Bounds: every variable at its bounds' midpoint (Moco's
  /// "bounds" guess; solve/solve_guess.hpp).
  enum class Guess { Inverse, Reference, Bounds };
  Guess guess = Guess::Inverse;
};

struct KinematicsTrackingProblem {
  KinematicsTrackingProblem();
  ~KinematicsTrackingProblem();
  KinematicsTrackingProblem(KinematicsTrackingProblem&&) noexcept;
  KinematicsTrackingProblem& operator=(KinematicsTrackingProblem&&) noexcept;
  std::unique_ptr<MusculoskeletalProblem> dynamics;
  std::unique_ptr<OcpProblem> ocp;
  std::unique_ptr<Transcription> transcription;
  /// G × n_z, as KinematicsTrackingOptions::guess says.
  Eigen::MatrixXd guess;
  /// G × n_I: the tracked q_ref, u_ref at the grid times.
  Eigen::MatrixXd referenceValues, referenceSpeeds;
  /// The goal of each cost term, in cost order (the solution header's objective_<name>).
  std::vector<std::string> costNames;
};

/// `inverseTrajectory`: a solution of the case's inverse problem (G × its n_z) for
/// Guess::Inverse (Error when null there); unused otherwise.
KinematicsTrackingProblem buildKinematicsTracking(const InverseCase& inverseCase,
                                                  const Eigen::MatrixXd* inverseTrajectory,
                                                  const KinematicsTrackingOptions& options = {});

}  // namespace musco

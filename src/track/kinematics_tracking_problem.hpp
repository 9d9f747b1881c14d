#pragma once
// The inverse problem of an InverseCase solved with real dynamics (issue 12 acceptance: "the
// inverse problem solved as a full-dynamics problem with the kinematics tracked tightly gives
// the prescribed-kinematics solution back"): the same model, muscles, actuators, external
// loads, window and grid, but q, u are states (dynamics/musculoskeletal_problem.hpp) and the
// prescribed kinematics q_ref(t), u_ref(t) (the inverse case's splines) are tracked:
//   min  Σ_m w_e e_m² + Σ_a w_a x_a² + w_ζ Σ_m ζ_m²                   (the inverse's costs)
//        + W_q Σ_i (q_i − q_ref,i(t))² + W_u Σ_i (u_i − u_ref,i(t))²   (tracking)
//   s.t. the full dynamics, a_m(t0) = e_m(t0) (as the inverse), bounds, and optionally
//        |q_i − q_ref,i(t_k)| ≤ ε at every grid point (ocp/constraints/state_deviation_constraint).
// Every term is integrated with the transcription's quadrature weights. With W_q, W_u → ∞ the
// solution tends to the prescribed-kinematics one (the multibody equations with q, u, u̇ of
// the splines are the inverse's force balance); the difference left at finite weights is the
// tracking error times the weights, and the collocation of q, u (Hermite–Simpson on the
// splines: O(h⁴)).
#include <Eigen/Core>
#include <memory>

#include "dynamics/musculoskeletal_problem.hpp"
#include "ocp/ocp_problem.hpp"
#include "transcription/transcription.hpp"

namespace musco {

struct InverseCase;

struct KinematicsTrackingOptions {
  bool implicit = false;
  double valueWeight = 1e4;  ///< W_q (per rad² or m²)
  double speedWeight = 1e2;  ///< W_u (per (rad/s)² or (m/s)²)
  /// ≥ 0: also |q_i − q_ref,i(t_k)| ≤ this at every grid point (rad or m), a path constraint:
  /// the tracking's tight limit, W_q → ∞ (problem.md §2).
  double valueTolerance = -1;
};

struct KinematicsTrackingProblem {
  KinematicsTrackingProblem();
  ~KinematicsTrackingProblem();
  KinematicsTrackingProblem(KinematicsTrackingProblem&&) noexcept;
  std::unique_ptr<MusculoskeletalProblem> dynamics;
  std::unique_ptr<OcpProblem> ocp;
  std::unique_ptr<Transcription> transcription;
  /// G × n_z: q, u (and υ) from the splines, muscles and actuators from `inverseTrajectory`.
  Eigen::MatrixXd guess;
};

/// `inverseTrajectory`: a solution of the case's inverse problem (G × its n_z) for the guess.
KinematicsTrackingProblem buildKinematicsTracking(const InverseCase& inverseCase,
                                                  const Eigen::MatrixXd& inverseTrajectory,
                                                  const KinematicsTrackingOptions& options = {});

}  // namespace musco

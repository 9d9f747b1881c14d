#pragma once
// Full forward dynamics of a model driven by controls on a grid (problem.md §3, second item;
// issue 6 item 2): the multibody system with its muscles and actuators, integrated by CVODES
// from the problem's initial state, and each compared state's drift from the reference versus
// time. The input is a plain ForwardProblem (forward_problem.hpp): an inverse solution
// (inverse_forward_problem.hpp) and a `musco solve` solution (solve_forward_problem.hpp) are two
// producers of it.
//
// State y = [q_I, u_I, a_m (muscles with activation dynamics), x_m = F̃T_m (compliant tendons)],
// I = the integrated coordinates (E); dependents and locked coordinates follow from q_I
// (model/forward_dynamics.hpp). At (t, y):
//   lMT, vMT, r = Cᵀ τ_unit       MuscleGeometry::calcFrame at the current q, u
//   F_T,m = Fmax·x_m (compliant),  (dF_T/da)·a + F_T(0) (rigid; a = e(t) without activation
//           dynamics)
//   Q_I = Σ_m r_Im F_T,m + C_Iᵀ (Σ_a g_a x_a(t) + τ_limit) + K_P (q_ref − q_I) + K_D (u_ref − u_I)
//   u̇_I = M_r⁻¹ (Q_I − C_Iᵀ τ_ID(q, u, ċ))      (gravity and external loads in τ_ID)
//   q̇_I = u_I,  ȧ = f_act(e(t), a),  ẋ = explicit tendon dynamics at (lMT, vMT, a, x)
// with e(t), x_a(t) the transcription's control interpolant (grid_interpolation.hpp), g_a the
// generalized force of a unit control of actuator a (model/actuator_unit_forces.hpp), τ_limit
// the CoordinateLimitForces (model/coordinate_limit_force.hpp), q_ref, u_ref the reference.
// The PD term (`trackGains`) is the optional stabiliser: K_P in N·m/rad (N/m), K_D in N·m·s/rad
// (N·s/m), on every integrated coordinate; its forces are reported, so a user sees how much
// correction the open-loop controls need.
//
// Integrator choice: CVODES BDF with Newton iterations; the Jacobian (forward_ode.hpp) is
// forward differences of f in q and u (column j: δ_j = √ε·max(|y_j|, 1)), since f goes
// through Simbody and the muscle paths, and exact in the muscle states (the activation and
// tendon dynamics are stiff: Adams/functional iteration would need steps of the order of the
// tendon's time constant). The f evaluations spent on these
// differences are counted in `finiteDifferenceEvaluations`. rtol 1e-6, atol 1e-8 by default.
//
// With the reference's accelerations (ForwardProblem::referenceAccelerations), the forward
// model is first checked against the producer's: at every grid point on the reference state
// with the producer's muscle states and controls, M_r (u̇_I − u̇_ref) (for an inverse solution,
// its force-balance residual recomputed through this path) should be ≈ 0.
// Reported, at the grid times t_k, for each compared state s (the values q_e, then the speeds
// u_e when the problem names them, then the named muscle states against the producer's): drift_ks =
// y_s(t_k) − y_ref,s(t_k), drift_end_s (at t1), drift_rms_s = √(Σ_k drift_ks² / G), drift_max_s,
// the first t_k at which a value's |drift| exceeds 1° (rotational) or 1 cm (translational; speeds
// have no threshold), and, with gains, the PD generalized force per coordinate:
// tracking_force_rms_e, tracking_force_max_e. A failed integration (an open-loop gait falls) is a
// result: `failure` says why, rows after it are NaN; so is a stop once a value's drift exceeds 30°
// or 30 cm (`stopped`: the model fell), after which drift_end is null and the threshold times are
// those reached before.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "verify/forward_problem.hpp"
#include "verify/integrator_settings.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct ForwardOptions {
  bool track = false;
  double trackKp = 0, trackKd = 0;
  IntegratorTolerances tolerances{1e-6, 1e-8, 20000, 0};
  double rotationalThreshold = 0.017453292519943295;  ///< rad (1°)
  double translationalThreshold = 0.01;               ///< m
  /// The simulation stops (a reported result, `stopped`) once a coordinate's |drift| at a grid
  /// time exceeds these: the model has fallen and the rest of the window says nothing more
  /// (and, chaotic, costs most of the steps). ≤ 0: never stop.
  double stopRotational = 0.5235987755982988;  ///< rad (30°)
  double stopTranslational = 0.3;              ///< m
};

struct ForwardReport {
  std::vector<double> times;                 ///< grid times (G)
  std::vector<std::string> coordinateNames;  ///< integrated coordinates (E)
  std::vector<bool> rotational;              ///< per coordinate (threshold 1° or 1 cm)
  /// The compared states: the values q_e, then the speeds u_e (when the problem names them),
  /// then the named muscle states (activations, then normalized tendon forces).
  enum class StateKind { Value, Speed, Muscle };
  std::vector<std::string> stateNames;
  std::vector<StateKind> stateKinds;
  std::vector<int> stateCoordinates;             ///< e of a value or speed, −1 for a muscle state
  Eigen::MatrixXd drift;                         ///< G × S, y − y_ref; NaN after a failure
  Eigen::VectorXd driftEnd, driftRms, driftMax;  ///< per state (end: NaN if not reached)
  Eigen::VectorXd driftLast;                     ///< per state, at the last grid time reached
  /// per state; NaN: not within the time reached (speeds, muscle states: always NaN, no
  /// threshold)
  std::vector<double> driftTimeExceeding;
  bool track = false;
  double trackKp = 0, trackKd = 0;
  /// G × E: M_r (u̇_I − u̇_ref) at each grid point on the reference state with the producer's
  /// muscle states and controls (N·m or N) = an inverse solution's force-balance residual
  /// recomputed through the forward model; ≈ 0 when the forward model is the producer's.
  /// Empty without ForwardProblem::referenceAccelerations.
  Eigen::MatrixXd balanceResidual;
  Eigen::VectorXd balanceResidualMax;  ///< per coordinate, max |·| over the grid (or empty)
  Eigen::MatrixXd trackingForce;       ///< G × E (N·m or N), zero without gains
  Eigen::VectorXd trackingForceRms, trackingForceMax;
  IntegratorStatistics statistics;
  double reachedTime = 0;  ///< the last time reached (t1 on success)
  double seconds = 0;      ///< wall time of the integration
  std::string failure;     ///< empty unless the integrator failed
  std::string stopped;     ///< empty unless stopped by the drift limits (the model fell)
  bool succeeded() const { return failure.empty(); }
  bool reachedEnd() const { return failure.empty() && stopped.empty(); }
  int numCoordinates() const { return static_cast<int>(coordinateNames.size()); }
  bool isSpeed(int s) const { return stateKinds[s] == StateKind::Speed; }
  bool isMuscleState(int s) const { return stateKinds[s] == StateKind::Muscle; }
  /// "rad", "m", "rad/s", "m/s" or "" (muscle states are dimensionless).
  std::string stateUnit(int s) const;
};

/// Throws Error when the problem's sizes do not agree (a producer's bug); integration failures
/// are reported in `failure`.
MUSCO_VERIFY_API ForwardReport simulateForward(const ForwardProblem& problem,
                                               const ForwardOptions& options = {});

/// The report as the "forward" JSON object (keys drift_end, drift_time_exceeding_threshold,
/// drift_rms, drift_max, track_gains, tracking_force_rms, tracking_force_max, statistics,
/// reached_time, failure, seconds); NaN is written as null.
MUSCO_VERIFY_API std::string toJson(const ForwardReport& report, int indent = 2);

/// `verifyJson` (a JSON object, toJson of a VerifyReport) with the key "forward" added.
MUSCO_VERIFY_API std::string addForwardJson(const std::string& verifyJson,
                                            const ForwardReport& report, int indent = 2);

/// Per-coordinate drift lines for a terminal.
MUSCO_VERIFY_API std::string formatSummary(const ForwardReport& report);

}  // namespace musco

#pragma once
// Full forward dynamics of an inverse solution (problem.md §3, second item; issue 6 item 2):
// the multibody system with its muscles and actuators (reserves included) driven by the
// solution's controls, integrated by CVODES from the solution's initial state, and each
// balanced coordinate's drift from the prescribed kinematics versus time.
//
// State y = [q_I, u_I, a_m (muscles with activation dynamics), x_m = F̃T_m (compliant tendons)],
// I = the balanced coordinates (E); dependents and locked coordinates follow from q_I
// (model/forward_dynamics.hpp). At (t, y):
//   lMT, vMT, r = Cᵀ τ_unit       MuscleGeometry::calcFrame at the current q, u
//   F_T,m = Fmax·x_m (compliant),  (dF_T/da)·a + F_T(0) (rigid; a = e(t) without activation
//           dynamics)
//   Q_I = Σ_m r_Im F_T,m + C_Iᵀ Σ_a ĝ_a x_a(t) + K_P (q_ref − q_I) + K_D (u_ref − u_I)
//   u̇_I = M_r⁻¹ (Q_I − C_Iᵀ τ_ID(q, u, ċ))      (gravity and external loads in τ_ID)
//   q̇_I = u_I,  ȧ = f_act(e(t), a),  ẋ = explicit tendon dynamics at (lMT, vMT, a, x)
// with e(t), x_a(t) the transcription's control interpolant (grid_interpolation.hpp), ĝ_a the
// CoordinateActuator's optimal force on its coordinate, q_ref, u_ref the prescribed kinematics
// (the same splines the inverse problem was computed from). The PD term (`trackGains`) is the
// optional stabiliser: K_P in N·m/rad (N/m), K_D in N·m·s/rad (N·s/m), on every balanced
// coordinate; its forces are reported, so a user sees how much correction the open-loop
// solution needs.
// Initial state: q_I, u_I = q_ref(t0), u_ref(t0) (dependents completed from them: on the
// constraints by construction); a, x from the solution's first grid point.
//
// Integrator choice: CVODES BDF with Newton iterations; the Jacobian is forward differences
// of f computed here (column j: δ_j = √ε·max(|y_j|, 1)), since f goes through Simbody and the
// muscle paths (the activation and tendon dynamics are stiff: Adams/functional iteration would
// need steps of the order of the tendon's time constant). The f evaluations spent on these
// differences are counted in `finiteDifferenceEvaluations`. rtol 1e-6, atol 1e-8 by default.
//
// Before integrating, the forward model is checked against the inverse one: at every grid
// point on the prescribed state, M_r (u̇_I − u̇_ref) (the solution's force-balance residual
// recomputed through this path: geometry, tendon forces, actuators, loads) should be ≈ 0.
// Reported, at the grid times t_k: drift_ke = q_I,e(t_k) − q_ref,e(t_k) (rad or m),
// drift_end_e (at t1), drift_rms_e = √(Σ_k drift_ke² / G), the first t_k at which |drift|
// exceeds 1° (rotational) or 1 cm (translational), and, with gains, the PD generalized force
// at the grid times: tracking_force_rms_e, tracking_force_max_e (max |·|). A failed integration
// (an open-loop gait falls) is a result: `failure` says why, rows after it are NaN; so is a
// stop once the drift exceeds 30° or 30 cm (`stopped`: the model fell), after which drift_end
// is null and the threshold times are those reached before.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "verify/integrator_settings.hpp"
#include "verify/verify_export.hpp"

namespace musco {

struct InverseCase;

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
  std::vector<double> times;                     ///< grid times (G)
  std::vector<std::string> coordinateNames;      ///< balanced coordinates (E)
  std::vector<bool> rotational;                  ///< per coordinate (threshold 1° or 1 cm)
  Eigen::MatrixXd drift;                         ///< G × E, q − q_ref; NaN after a failure
  Eigen::VectorXd driftEnd, driftRms, driftMax;  ///< per coordinate (end: NaN if not reached)
  Eigen::VectorXd driftLast;                     ///< per coordinate, at the last grid time reached
  std::vector<double> driftTimeExceeding;  ///< per coordinate; NaN: not within the time reached
  bool track = false;
  double trackKp = 0, trackKd = 0;
  /// G × E: M_r (u̇_I − u̇_ref) at each grid point on the prescribed state with the solution's
  /// muscle states and controls (N·m or N) = the solution's force-balance residual recomputed
  /// through the forward model; ≈ 0 when the forward model is the inverse problem's.
  Eigen::MatrixXd balanceResidual;
  Eigen::VectorXd balanceResidualMax;  ///< per coordinate, max |·| over the grid
  Eigen::MatrixXd trackingForce;       ///< G × E (N·m or N), zero without gains
  Eigen::VectorXd trackingForceRms, trackingForceMax;
  IntegratorStatistics statistics;
  double reachedTime = 0;  ///< the last time reached (t1 on success)
  double seconds = 0;      ///< wall time of the integration
  std::string failure;     ///< empty unless the integrator failed
  std::string stopped;     ///< empty unless stopped by the drift limits (the model fell)
  bool succeeded() const { return failure.empty(); }
  bool reachedEnd() const { return failure.empty() && stopped.empty(); }
};

/// `trajectory`: G × n_z at the problem's grid (InverseSolution::trajectory). Throws Error when
/// its size does not match; integration failures are reported in `failure`.
MUSCO_VERIFY_API ForwardReport simulateForward(const InverseCase& inverseCase,
                                               const Eigen::MatrixXd& trajectory,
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

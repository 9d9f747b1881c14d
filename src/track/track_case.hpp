#pragma once
// `musco track`: MocoTrack's problem (issue 13; Moco's MocoTrack::initialize) on an inverse
// case's model, data and grid, with the coordinates' values (and speeds, with trackSpeeds)
// tracking the filtered kinematics instead of being prescribed
// (track/kinematics_tracking_problem.hpp):
//   min  W Σ_i w_i ∫ (q_i − q_ref,i)² dt + W Σ_i w'_i ∫ (u_i − u_ref,i)² dt   (state tracking)
//        + w_c ∫ Σ_controls x² dt                          (control_effort, MocoControlGoal)
//        [+ w_a ∫ Σ_m a_m² dt]                             (--minimize-activations)
//   s.t. explicit (default, as MocoTrack) or implicit multibody dynamics, the muscles' activation
//        and implicit tendon dynamics, coordinate values within the model's ranges, speeds ±50.
// q_ref is the kinematics table splined as `musco inverse` splines it (after --filter);
// u_ref its spline derivative (MocoTrack's track_reference_position_derivatives). The default
// weights are MocoTrack's: W = 1, w_i = w'_i = 1, w_c = 0.001; its tolerances 1e-2.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "inverse/inverse_options.hpp"
#include "io/table.hpp"
#include "nlp/ipopt_solver.hpp"
#include "solve/solve_case.hpp"
#include "track/kinematics_tracking_problem.hpp"

namespace musco {

struct InverseCase;

struct TrackOptions {
  /// Model, kinematics (the states reference), loads, actuators, welds, muscles removed,
  /// reserves, filter, window, mesh, scheme, tendons, tolerances, as `musco inverse` reads them.
  InverseOptions problem;
  bool implicit = false;      ///< --dynamics implicit
  double trackingWeight = 1;  ///< W (MocoTrack's states_global_tracking_weight)
  bool trackSpeeds = false;   ///< track u_ref too
  /// Per-state weights by path (/jointset/<joint>/<coord>/value or /speed, or a coordinate's
  /// name for its value): w_i, w'_i; states not named keep 1.
  std::vector<std::pair<std::string, double>> weights;
  double controlWeight = 1e-3;  ///< w_c
  double activationWeight = 0;  ///< w_a (0: none)
  /// w_ζ: MocoInverse's ratio 0.01 to w_c (MocoTrack has none: 0; then the tendon force
  /// rates are free and the tendon states do not replay forward).
  double implicitDerivativeWeight = 1e-5;
  /// "bounds", "reference" (MocoTrack's apply_tracked_states_to_guess), "inverse" (the
  /// reference and the `musco inverse` solution of the same data), or a solution file.
  std::string initialGuess = "reference";
  /// "exact-analytic" (default: 7–13 iterations on the torque-driven gait, against 37–49 with
  /// Moco's "limited-memory"), "limited-memory" or "exact" (docs/solve.md, [solver] hessian).
  std::string hessian = "exact-analytic";
};

struct TrackCase {
  TrackCase();
  ~TrackCase();
  TrackOptions options;
  std::unique_ptr<InverseCase> inverse;
  KinematicsTrackingProblem problem;
  std::vector<std::string> notes;
};

/// Throws InputError naming the option, file, column or element.
std::unique_ptr<TrackCase> prepareTrack(const TrackOptions& options);

/// `onIteration` (optional): called after every Ipopt iteration (nlp/ipopt_solver.hpp).
SolveSolution solveTrack(const TrackCase& trackCase, bool progress,
                         IterationCallback onIteration = {});

/// The solution in Moco's trajectory layout (solve/solve_solution.hpp).
Table makeTrackSolutionTable(const TrackCase& trackCase, const SolveSolution& solution);

/// Derived quantities at the solution's grid times, as `musco inverse --outputs` writes them
/// (inverse/solution_tables.hpp) with lMT and vMT at the solution's own (q, u): per muscle
/// `/forceset/<m>|tendon_force` (N), `|fiber_length` (m), `|normalized_fiber_length`,
/// `|fiber_velocity` (m/s), `|pennation_angle` (rad), `|active_fiber_force_along_tendon`,
/// `|passive_fiber_force_along_tendon` (N); per actuator `/forceset/<a>|actuation` (N·m or N);
/// per tracked coordinate `<coord path>|tracking_error` (q − q_ref, rad or m).
Table makeTrackOutputsTable(const TrackCase& trackCase, const SolveSolution& solution);

/// Per independent coordinate: its tracking error q − q_ref over the grid points (RMS over
/// them, unweighted; rad or m).
struct TrackingError {
  std::string coordinate;
  bool rotational = true;
  double rms = 0, max = 0;
};
std::vector<TrackingError> calcTrackingErrors(const TrackCase& trackCase,
                                              const Eigen::MatrixXd& trajectory);

/// Per non-muscle actuator (reserves, residuals, the model's CoordinateActuators): its force
/// x·F_opt over the grid (N·m or N).
struct ActuatorEffort {
  std::string name;
  double rms = 0, max = 0;
};
std::vector<ActuatorEffort> calcActuatorEfforts(const TrackCase& trackCase,
                                                const Eigen::MatrixXd& trajectory);

}  // namespace musco

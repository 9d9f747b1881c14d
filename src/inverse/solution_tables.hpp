#pragma once
// The tables `musco inverse` writes (problem.md §4).
//
// Solution (Moco-compatible MocoTrajectory layout, STO v3): time at every grid point (mesh
// points and Hermite–Simpson midpoints); states — `/jointset/<joint>/<coord>/value|speed` of the
// prescribed kinematics, then `/forceset/<muscle>/activation` and
// `/forceset/<muscle>/normalized_tendon_force`; controls `/forceset/<muscle>` (excitations)
// and `/forceset/<actuator>`; no multipliers (couplers are eliminated exactly, see
// muscle_redundancy_precompute.hpp); derivatives `/forceset/<muscle>/implicitderiv_normalized_
// tendon_force`. Header: num_states num_controls num_multipliers num_derivatives num_parameters
// success status objective num_iterations solver_duration objective_<term>.
//
// Outputs (derived quantities at the same times): per muscle `/forceset/<m>|tendon_force` (N),
// `|fiber_length` (m), `|normalized_fiber_length`, `|fiber_velocity` (m/s), `|pennation_angle`
// (rad), `|active_fiber_force_along_tendon` and `|passive_fiber_force_along_tendon` (N); per
// actuator `/forceset/<a>|actuation` (control × optimal force, N·m or N); per balanced
// coordinate `<coord>|net_generalized_force` (τ_net, what muscles and actuators must supply) and
// `<coord>|force_balance_residual`.
#include "inverse/inverse_pipeline.hpp"
#include "io/table.hpp"

namespace musco {

Table makeSolutionTable(const InverseCase& inverseCase, const InverseSolution& solution);

/// The trajectory (G × n_z) of a solution table written by makeSolutionTable for this case:
/// columns matched by name, times checked against the case's grid (1e-9 s). Throws InputError
/// naming the file and the first missing column or mismatched time (a solution of another
/// window, mesh or transcription).
Eigen::MatrixXd readSolutionTrajectory(const InverseCase& inverseCase, const Table& table);
Table makeOutputsTable(const InverseCase& inverseCase, const InverseSolution& solution);

}  // namespace musco

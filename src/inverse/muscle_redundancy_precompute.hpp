#pragma once
// The precompute of the prescribed-kinematics problem (problem.md §1 item 2): at every grid
// time t_k, from the splines of the (optionally filtered) coordinates,
//   q, u, u̇                 (PrescribedKinematics; coupler dependents from their couplers)
//   τ_ID = M u̇ + C − Jᵀ F    (SimbodyModel, gravity and external loads, muscles excluded)
//   τ_lim                     (the model's CoordinateLimitForces at q, u: passive, known)
//   lMT, vMT, r = Cᵀτ_unit    (MuscleGeometry, OpenSim's path and moment-arm rules)
// and, for each balanced coordinate e (unlocked, not a coupler dependent),
//   τ_net,e = (Cᵀ (τ_ID − τ_lim))_e,   g_ea = (Cᵀ ĝ_a)_e
// where C is the coupling matrix (column e: 1 at e, s·f'(q_e) at a coordinate it drives) and
// ĝ_a the generalized force of one unit of actuator a's control at the state (Coordinate,
// Point and TorqueActuators: model/actuator_unit_forces.hpp). Projecting by C eliminates the
// coupler multipliers exactly.
#include <vector>

#include "inverse/muscle_redundancy_data.hpp"

namespace musco {

class SimbodyModel;
class PrescribedKinematics;
class AppliedLoads;
class MuscleGeometry;

/// `muscles` and `actuators` are indices into the model's ModelSpec muscles and actuators, in
/// the order the problem uses them. `loads` may be null.
MuscleRedundancyData computeMuscleRedundancyData(
    const SimbodyModel& model, const PrescribedKinematics& kinematics, const AppliedLoads* loads,
    const MuscleGeometry& geometry, const std::vector<int>& muscles,
    const std::vector<int>& actuators, const std::vector<double>& times);

/// Indices of the coordinates that get a force balance: not locked, not a coupler dependent.
std::vector<int> balancedCoordinates(const struct ModelSpec& spec);

}  // namespace musco

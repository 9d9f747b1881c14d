#pragma once
// Inverse dynamics over the frames of a prescribed motion, as OpenSim's InverseDynamicsTool
// (../shared/docs/opensim-algorithms.md §4 steps 9–10): for each frame time t_i,
//   τ(t_i) = M(q)u̇ + C(q, u) − Jᵀ F_body(gravity, external loads),   q, u, u̇ from the splines,
// no assembly or projection (constraint violations pass through). Output table: column
// `<coord>_moment` (rotational, N·m) or `<coord>_force` (translational or coupled, N) per
// coordinate, in ModelSpec (multibody-tree) order; rows at the frame times.
#include <string>
#include <vector>

#include "io/table.hpp"
#include "model/applied_loads.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"

namespace musco {

/// "<name>_moment" for a rotational coordinate, "<name>_force" otherwise.
std::string generalizedForceLabel(const CoordinateSpec& coordinate);

/// `loads` may be null. `frames` index PrescribedKinematics::rowTimes().
Table solveInverseDynamics(const SimbodyModel& model, const PrescribedKinematics& kinematics,
                           const AppliedLoads* loads, const std::vector<int>& frames);

}  // namespace musco

#pragma once
// Generalized force of one unit of control of each non-muscle actuator, at one state
// (OpenSim CoordinateActuator, PointActuator, TorqueActuator; units N·m or N per unit control,
// the optimal force included):
//   CoordinateActuator:  g = F_opt e_k                                   (coordinate k)
//   PointActuator:       g = F_opt J_s(b, p)ᵀ d̂_G,  d̂_G = d/|d| (R_GB d/|d| unless global),
//                        p = the point in body b (X_GB⁻¹ p if point_is_global)
//   TorqueActuator:      g = F_opt (J_ω(A) − J_ω(B))ᵀ â_G,  â_G = a/|a| (R_GA a/|a| unless global)
// J_s = station Jacobian ∂v/∂u (BodyKinematics). The body-torque term uses stations only: a
// torque T on body b equals the forces ½ T × r_i at the stations r_i = R_GB e_i (i = x, y, z)
// with −½ T × r_i at the origin, since Σ_i r_i × (T × r_i) = 2T, so
//   J_ω(b)ᵀ T = Σ_i (J_s(b, e_i) − J_s(b, 0))ᵀ (½ T × r_i).
#include <Eigen/Dense>
#include <vector>

#include "io/model_spec.hpp"
#include "model/body_kinematics.hpp"

namespace musco {

/// Column a of `out` (numCoordinates × actuators.size()) = g of spec.actuators[actuators[a]].
void calcActuatorUnitForces(const ModelSpec& spec, const std::vector<int>& actuators,
                            const BodyKinematics& kinematics, Eigen::MatrixXd& out);

}  // namespace musco

#pragma once
// Holonomic constraints that hold a point of a body on a line fixed in ground (Simbody's
// Constraint::PointOnLine; OpenSim's PointOnLineConstraint), in the reduced coordinates I of
// model/forward_dynamics.hpp:
//   φ(q) = Nᵀ (p_G(q) − P)                        (k rows, m)
//   G(q) = ∂φ/∂q_I = Nᵀ J_s(q) C_I(q)             (k × n_I)
// where p_G is the station s of body b in ground, J_s its station Jacobian (3 × n_coordinates,
// model/body_kinematics.hpp), C_I the coupling columns of the independent coordinates and N the
// line's k ≤ 2 unit normals (3 × k): two for a 3D line, one for a planar model whose motion
// stays in the plane spanned by the line and the other normal.
#include <Eigen/Dense>
#include <vector>

#include "model/body_kinematics.hpp"

namespace musco {

struct PointOnLine {
  int body = -1;                                     ///< ModelSpec body index
  Eigen::Vector3d station{0, 0, 0};                  ///< in the body frame (m)
  Eigen::Vector3d point{0, 0, 0};                    ///< a point of the line, in ground (m)
  Eigen::Matrix<double, 3, Eigen::Dynamic> normals;  ///< unit normals of the line, 3 × k
};

/// Σ_c k_c rows over the constraints.
int numConstraintRows(const std::vector<PointOnLine>& constraints);

/// φ at the kinematics' state (rows stacked per constraint).
void calcConstraintErrors(const std::vector<PointOnLine>& constraints, const BodyKinematics& k,
                          Eigen::Ref<Eigen::VectorXd> phi);

/// Ġ u_I = Nᵀ (J ċ + J̇ u) at the kinematics' state (ċ: the coupler dependents' acceleration
/// bias, model/forward_dynamics.hpp), so that φ̈ = G u̇_I + Ġ u_I.
void calcConstraintAccelerationBias(const std::vector<PointOnLine>& constraints,
                                    const BodyKinematics& k, const Eigen::VectorXd& dependentBias,
                                    Eigen::Ref<Eigen::VectorXd> bias);

/// G (rows × n_I) at the kinematics' state; `couplingI`: C_I (n_coordinates × n_I) at that state
/// (ForwardDynamics::independentCoupling).
void calcConstraintJacobian(const std::vector<PointOnLine>& constraints, const BodyKinematics& k,
                            const Eigen::MatrixXd& couplingI, Eigen::Ref<Eigen::MatrixXd> G);

}  // namespace musco

#pragma once
// Poses and Jacobians of a multibody model at one state, the interface muscle paths are
// evaluated against (opensim-algorithms.md §1, §3). Positions in metres, angles in radians.
//   poseInGround(b)        X_GB, body 0 = ground
//   stationJacobian(b, s)  ∂p_G/∂q (3 × n) of station s fixed in body b, every coordinate
//                          treated as independent
//   frameJacobian(b)       (6 × n): rows 0–2 the angular velocity ω of B in G, rows 3–5 the
//                          velocity of B's origin, per unit q̇_k (the same convention)
//   stationAccelerationBias(b, s)  J̇u (3): the station's acceleration at u̇ = 0 (m/s²), so that
//                          a = J u̇ + J̇u with u̇ the speeds' derivatives of every coordinate
//   coordinateCoupling()   C (n × n): column k = coupling vector of coordinate k
//                          (1 at k, s·f'(q_k) at a coupler-dependent coordinate, 0 otherwise);
//                          moment arms are r = Cᵀ τ with τ the unit-tension generalized force.
// Implemented over Simbody by model/simbody_model.
#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace musco {

/// Poses and Jacobians of a model at one state; implemented over Simbody by model/simbody_model.
class BodyKinematics {
 public:
  virtual ~BodyKinematics() = default;
  virtual int numCoordinates() const = 0;
  virtual double coordinateValue(
      int coord) const = 0;  // q_k (rad or m), ModelSpec coordinate order
  virtual double coordinateSpeed(int coord) const = 0;         // u_k
  virtual Eigen::Isometry3d poseInGround(int body) const = 0;  // X_GB, body 0 = ground
  /// ∂p_G/∂q (3 × numCoordinates) of a station fixed in `body`, each coordinate treated as
  /// independent.
  virtual Eigen::Matrix3Xd stationJacobian(int body,
                                           const Eigen::Vector3d& stationInBody) const = 0;
  /// J̇u of a station fixed in `body` at the current q, u (m/s²).
  virtual Eigen::Vector3d stationAccelerationBias(int body,
                                                  const Eigen::Vector3d& stationInBody) const = 0;
  /// (6 × numCoordinates): ω of the body (rows 0–2) and the velocity of its origin (rows 3–5)
  /// per unit q̇_k. Default from station Jacobians: with r_i = R e_i and D_i = J(e_i) − J(0) =
  /// [ω]× r_i, ω = ½ Σ_i r_i × D_i.
  virtual Eigen::Matrix<double, 6, Eigen::Dynamic> frameJacobian(int body) const {
    const Eigen::Matrix3Xd J0 = stationJacobian(body, Eigen::Vector3d::Zero());
    const Eigen::Matrix3d R = poseInGround(body).linear();
    Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, J0.cols());
    J.setZero();
    J.bottomRows<3>() = J0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Matrix3Xd D = stationJacobian(body, Eigen::Vector3d::Unit(i)) - J0;
      for (Eigen::Index k = 0; k < J0.cols(); ++k)
        J.block<3, 1>(0, k) += 0.5 * R.col(i).cross(D.col(k));
    }
    return J;
  }
  /// C (numCoordinates × numCoordinates): column k = the coupling vector of coordinate k
  /// (1 at k, s·f'(q_k) at a coupler-dependent coordinate, 0 for locked/unrelated).
  virtual Eigen::MatrixXd coordinateCoupling() const = 0;
};

}  // namespace musco

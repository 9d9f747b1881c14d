#pragma once
// Poses and Jacobians of a multibody model at one state, the interface muscle paths are
// evaluated against (opensim-algorithms.md §1, §3). Positions in metres, angles in radians.
//   poseInGround(b)        X_GB, body 0 = ground
//   stationJacobian(b, s)  ∂p_G/∂q (3 × n) of station s fixed in body b, every coordinate
//                          treated as independent
//   coordinateCoupling()   C (n × n): column k = coupling vector of coordinate k
//                          (1 at k, s·f'(q_k) at a coupler-dependent coordinate, 0 otherwise);
//                          moment arms are r = Cᵀ τ with τ the unit-tension generalized force.
// Implemented over Simbody by model/simbody_model.
#include <Eigen/Dense>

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
  /// C (numCoordinates × numCoordinates): column k = the coupling vector of coordinate k
  /// (1 at k, s·f'(q_k) at a coupler-dependent coordinate, 0 for locked/unrelated).
  virtual Eigen::MatrixXd coordinateCoupling() const = 0;
};

}  // namespace musco

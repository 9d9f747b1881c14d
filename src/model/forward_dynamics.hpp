#pragma once
// ForwardDynamics: accelerations of a SimbodyModel's independent coordinates under applied
// generalized forces, for forward simulation (problem.md §3, "Full forward dynamics").
//
// State: q_I, u_I of the independent coordinates I (unlocked, not a coupler dependent; the
// balanced coordinates of the inverse problem). The full q, u are completed from them: coupler
// dependents q_d = s·f(q_i), u_d = s·f'(q_i)·u_i; locked coordinates hold `lockedValues`, u = 0.
// Constraints are therefore satisfied exactly at every state (no drift off the coupler manifold,
// no projection), and the equations of motion are the coupler-projected ones:
//   C_Iᵀ (M(q) u̇ + b(q, u) − f_gravity − Jᵀ F_ext) = Q_I,      u̇ = C_I u̇_I + ċ(q, u)
//   ⇒  M_r u̇_I = Q_I − C_Iᵀ τ_ID(q, u, ċ),        M_r = C_Iᵀ M C_I      (n_I × n_I, SPD)
// where C_I holds the coupling-matrix columns of I (model/body_kinematics.hpp), ċ the dependents'
// s·f''(q_i)·u_i² (u̇_I = 0), τ_ID SimbodyModel's inverse dynamics (gravity and the external
// loads included) and Q_I the applied generalized forces projected by C_Iᵀ (muscle moment arms
// from MuscleGeometry::calcFrame are already Cᵀ τ_unit, so Q_I,e = Σ_m r_em F_T,m + …).
// Constraint forces are orthogonal to the columns of C, so projecting eliminates them exactly,
// as the inverse problem's force balance does (inverse/muscle_redundancy_data.hpp).
// M_r is built from n_I + 1 inverse-dynamics calls (τ_ID is affine in u̇: column j is
// C_Iᵀ(τ_ID(q, 0, C_I e_j) − τ_ID(q, 0, 0)), at u = 0 and without loads) and solved by Cholesky
// (LDLᵀ). q̇_I = u_I: models whose
// independent coordinates belong to Ball or Free joints (u = angular velocity) are refused.
// Cost: (n_I + 1) inverse dynamics (about 8 µs each for 10 bodies) per evaluation.
#include <Eigen/Dense>
#include <vector>

#include "model/body_kinematics.hpp"
#include "model/simbody_model.hpp"

namespace musco {

class AppliedLoads;

class ForwardDynamics {
 public:
  /// `independent`: ModelSpec coordinate indices of I; `lockedValues` (size numCoordinates):
  /// the values of the locked coordinates (other entries ignored); `loads` may be null. The
  /// model and loads must outlive this object. Throws Error for a coupler dependent or locked
  /// coordinate in I, or a Ball/Free joint coordinate.
  ForwardDynamics(const SimbodyModel& model, const AppliedLoads* loads,
                  std::vector<int> independent, const Eigen::VectorXd& lockedValues);

  int numIndependent() const { return static_cast<int>(independent_.size()); }
  const std::vector<int>& independentCoordinates() const { return independent_; }
  const SimbodyModel& model() const { return model_; }
  const AppliedLoads* loads() const { return loads_; }
  const Eigen::VectorXd& lockedValues() const { return locked_; }

  /// Completes and sets the full state; kinematics() and the coupling are valid afterwards.
  void setState(double t, const Eigen::Ref<const Eigen::VectorXd>& qI,
                const Eigen::Ref<const Eigen::VectorXd>& uI);
  const BodyKinematics& kinematics() const { return model_.kinematics(ws_); }
  const Eigen::VectorXd& fullQ() const { return q_; }
  const Eigen::VectorXd& fullU() const { return u_; }

  /// C_Iᵀ τ (size n_I) of a full generalized-force vector τ (size numCoordinates) at the state.
  Eigen::VectorXd projectToIndependent(const Eigen::VectorXd& tau) const;

  /// u̇_I (size n_I) under projected applied forces Q_I, at the state last set. Changes the
  /// workspace's realized velocities (kinematics() stays valid: same q, u). M_r depends on q
  /// only: it is rebuilt only when q differs from the last call's (a u-only change costs one
  /// inverse dynamics), at u = 0 without loads, so its bits do not depend on which state
  /// built it.
  void calcAccelerations(const Eigen::Ref<const Eigen::VectorXd>& appliedForces,
                         Eigen::Ref<Eigen::VectorXd> udotI);
  /// C_Iᵀ τ_ID(q, u, C_I u̇_I + ċ) = M_r u̇_I + C_Iᵀ τ_ID(q, u, ċ): the projected generalized force
  /// the accelerations u̇_I need at the state last set (the implicit-dynamics residual's left
  /// side). One inverse dynamics; exact.
  void calcReducedInverseDynamics(const Eigen::Ref<const Eigen::VectorXd>& udotI,
                                  Eigen::Ref<Eigen::VectorXd> out);
  /// ċ (size numCoordinates): the coupler dependents' accelerations at u̇_I = 0, at the state
  /// last set; the full u̇ = C_I u̇_I + ċ.
  const Eigen::VectorXd& dependentAccelerationBias() const { return bias_; }
  /// C_I (numCoordinates × n_I) at the state last set.
  const Eigen::MatrixXd& independentCoupling() const { return couplingI_; }
  /// M_r at the q of the last calcAccelerations.
  const Eigen::MatrixXd& reducedMass() const { return massReduced_; }
  /// M_r⁻¹ b at the q of the last calcAccelerations (∂u̇_I/∂Q_I applied to b).
  Eigen::VectorXd solveMass(const Eigen::VectorXd& b) const { return ldlt_.solve(b); }
  /// The same into a preallocated x (size n_I): no allocation, for the OCP callbacks.
  void solveMass(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    x = b;
    ldlt_.solveInPlace(x);
  }

 private:
  const SimbodyModel& model_;
  const AppliedLoads* loads_;
  std::vector<int> independent_;
  Eigen::VectorXd locked_;
  mutable SimbodyModel::Workspace ws_;
  double t_ = 0;
  Eigen::VectorXd q_, u_, bias_, udot_, tau0_, tau_;
  Eigen::VectorXd massQ_;  ///< q at which massReduced_ was built (empty: none)
  Eigen::MatrixXd coupling_, couplingI_, massReduced_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

}  // namespace musco

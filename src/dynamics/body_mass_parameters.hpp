#pragma once
// Body masses as time-invariant parameters p of the multibody functions (issue #12: estimate a
// body mass from a trajectory it generated). With body b's mass centre and inertia per unit
// mass held, its mass m_b enters the equations of motion linearly: M(q), the velocity products
// and gravity are sums over bodies of terms proportional to each body's mass, so the reduced
// inverse dynamics of ForwardDynamics is affine in every parameter,
//   C_Iᵀ τ_ID(q, u, u̇; m) = C_Iᵀ τ_ID(q, u, u̇; m⁰) + Σ_p (m_p − m_p⁰) d_p(q, u, u̇)
//   d_p = C_Iᵀ [τ_ID(q, u, u̇; m⁰ with body b_p at 2 m_p⁰) − τ_ID(q, u, u̇; m⁰)] / m_p⁰  (n_I)
// (m⁰: the model's masses; u̇ = C_I υ + ċ; external loads cancel in the difference). Simbody's
// mass properties are topology-stage (MobilizedBody has no per-State setter, and re-realizing
// the topology per evaluation would rebuild the system), so d_p is the difference of the model
// and a copy whose body b_p has twice the mass and twice the central inertia: exact up to
// rounding, since τ_ID is affine in m_b. The implicit residual adds Σ_p (m_p − m_p⁰) d_p; its
// column ∂r/∂m_p = d_p is exact, and ∂²r/∂m_p∂υ = (M_r(2 m_p⁰) − M_r(m⁰))/m_p⁰ ≠ 0 (the only
// second derivative in m beyond those in q and u). The explicit dynamics solve the same affine
// equations for u̇, with s_p = (m_p − m_p⁰)/m_p⁰:
//   M_r(m) = M_r(m⁰) + Σ_p s_p (M_r,p − M_r(m⁰)),   b(m) = b(m⁰) + Σ_p s_p (b_p − b(m⁰))
//   u̇ = M_r(m)⁻¹ (Q − b(m)),   b = C_Iᵀ τ_ID(q, u, ċ),   ∂u̇/∂m_p = −M_r(m)⁻¹ d_p(q, u, u̇)
// (M_r,p, b_p: the doubled model's; the column exact, by the implicit function theorem on the
// affine residual). Cost: one inverse dynamics per parameter per implicit evaluation, n_I + 2
// per explicit one.
// Not thread safe (owned by a MultibodyEvaluator); clone() gives another thread its own, sharing
// the doubled models (immutable once built).
#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "model/forward_dynamics.hpp"

namespace musco {

struct BodyMassParameter {
  int body = -1;    ///< ModelSpec body index (≥ 1)
  int column = -1;  ///< m_b's column in z
};

class BodyMassParameters {
 public:
  /// The arguments of the reference ForwardDynamics (same coordinates, locks and loads). Throws
  /// Error for a body out of range, a body without mass, or a repeated body.
  BodyMassParameters(const SimbodyModel& model, const std::vector<int>& independent,
                     const Eigen::VectorXd& lockedValues, const AppliedLoads* loads,
                     std::vector<BodyMassParameter> parameters);
  ~BodyMassParameters();
  /// The same parameters on workspaces of their own (the doubled models shared).
  std::shared_ptr<BodyMassParameters> clone() const;

  const std::vector<BodyMassParameter>& parameters() const { return parameters_; }
  /// m_p⁰, the model's mass of parameter p's body (kg).
  double referenceMass(int p) const { return reference_[p]; }

  void setState(double t, const Eigen::VectorXd& qI, const Eigen::VectorXd& uI);
  /// d_p at the state last set and the accelerations υ, given `reduced` = C_Iᵀ τ_ID(…; m⁰) at
  /// the same υ (the reference model's calcReducedInverseDynamics).
  const Eigen::VectorXd& calcDirection(int p, const Eigen::VectorXd& upsilon,
                                       const Eigen::VectorXd& reduced);

  /// Explicit dynamics: u̇ = M_r(m)⁻¹ (Q − b(m)) at the state last set, `reference` the model's
  /// ForwardDynamics at that state, m from z.
  void calcAccelerations(ForwardDynamics& reference, const double* z, const Eigen::VectorXd& Q,
                         Eigen::VectorXd& udot);
  /// M_r(m)⁻¹ b into x, with M_r(m) of the last calcAccelerations.
  void solveMass(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

 private:
  std::vector<BodyMassParameter> parameters_;
  std::vector<double> reference_;
  BodyMassParameters() = default;
  void resizeBuffers(Eigen::Index n);

  std::vector<std::shared_ptr<const SimbodyModel>> models_;  // body b_p at twice its mass
  std::vector<std::unique_ptr<ForwardDynamics>> dynamics_;
  Eigen::VectorXd direction_, zero_, bias0_, bias_, scratch_;
  Eigen::MatrixXd mass_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
};

}  // namespace musco

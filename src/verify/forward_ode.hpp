#pragma once
// The right-hand side ẏ = f(t, y) of the forward simulation and its Jacobian, as CVODES sees
// them (the equations are in forward_simulation.hpp). Its own file so that a test can check
// the Jacobian against finite differences (tests/verify/forward_ode_test.cpp).
//
// Jacobian: the columns of q_I and u_I are forward differences of f (δ_j = √ε·max(|y_j|, 1)),
// since f goes through Simbody and the muscle paths; a u column reuses the moment arms of the
// unperturbed point (they depend on q only). The columns of the muscle states are exact: at
// fixed (q, u) a muscle state moves only its own derivatives and, through its tendon force,
//   ∂u̇_I/∂a_m = M_r⁻¹ r_Im ∂F_T/∂a (rigid tendon),  ∂u̇_I/∂x_m = M_r⁻¹ r_Im F_max (compliant).
#include <Eigen/Core>
#include <vector>

#include "model/coordinate_limit_force.hpp"
#include "model/forward_dynamics.hpp"
#include "model/geometry_batch.hpp"
#include "verify/forward_problem.hpp"
#include "verify/forward_simulation.hpp"
#include "verify/grid_interpolation.hpp"
#include "verify/ode_system.hpp"
#include "verify/verify_export.hpp"

namespace musco::internal {

class MUSCO_VERIFY_API ForwardOde final : public ExplicitOdeSystem {
 public:
  /// The problem, grid and options must outlive the system.
  ForwardOde(const ForwardProblem& p, const GridInterpolation& grid, const ForwardOptions& options);

  int numStates() const override { return n_; }
  const Eigen::MatrixXd& reducedMass() const { return dynamics_.reducedMass(); }
  int activationIndex(int m) const { return activationIndex_[m]; }
  int tendonIndex(int m) const { return tendonIndex_[m]; }
  long finiteDifferenceEvaluations() const { return fdEvaluations_; }

  /// y at grid point k with q_I, u_I given and the producer's muscle states of that row.
  void gridState(int k, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                 Eigen::VectorXd& y) const;

  /// K_P (q_ref − q) + K_D (u_ref − u) at (t, y); zero without tracking.
  Eigen::VectorXd trackingForce(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const;

  bool calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                      Eigen::Ref<Eigen::VectorXd> ydot) const override;
  bool calcJacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                    Eigen::Ref<Eigen::MatrixXd> jacobian) const override;

 private:
  const ForwardProblem& p_;
  const GridInterpolation& grid_;
  const ForwardOptions& options_;
  mutable ForwardDynamics dynamics_;
  mutable MuscleGeometry::Workspace gws_;
  int E_ = 0, n_ = 0;
  std::vector<int> activationIndex_, tendonIndex_;
  mutable Eigen::VectorXd lengths_, speeds_, tau_, applied_, f0_, f1_, yp_, qRef_, uRef_;
  mutable Eigen::MatrixXd arms_, unitForces_;
  std::vector<CoordinateLimitForce> limits_;
  mutable long fdEvaluations_ = 0;
  mutable bool keepMomentArms_ = false;
  mutable Eigen::VectorXd baseLengths_, baseSpeeds_;

  struct MusclePoint {
    double lMT, vMT, excitation, activation;
    int activationIndex, tendonIndex;  ///< in y, −1: none
  };
  /// Muscle m's inputs at (t, y) with these path lengths and speeds (all model muscles).
  MusclePoint musclePoint(int m, double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                          const Eigen::VectorXd& lengths, const Eigen::VectorXd& speeds) const;
};

}  // namespace musco::internal

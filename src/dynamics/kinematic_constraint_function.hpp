#pragma once
// The holonomic constraints of a model and their time derivatives as path constraints (theory
// guide: trapezoidal enforces the position level at mesh points; Hermite–Simpson the position,
// velocity and acceleration levels at mesh points), in the independent coordinates I:
//   position      y = φ(q)                                  (m)
//   velocity      y = φ̇ = G(q) u                            (m/s)
//   acceleration  y = φ̈ = G(q) υ + Ġ(q, u) u               (m/s²; υ the acceleration variables)
// with φ, G, Ġu of dynamics/point_on_line.hpp (Ġu exact: Simbody's station-Jacobian bias).
// Derivatives (dynamics/simbody_function.hpp): exact in the linear columns (∂φ̇/∂u = G,
// ∂φ̈/∂υ = G), central differences through Simbody in q (and u for φ̈, quadratic in u).
#include "dynamics/simbody_function.hpp"

namespace musco {

enum class ConstraintLevel { Position, Velocity, Acceleration };

class KinematicConstraintFunction : public SimbodyFunction {
 public:
  /// `accelerations`: the υ columns (acceleration level only; else empty).
  KinematicConstraintFunction(MultibodyEvaluator evaluator, int numInputs, ConstraintLevel level,
                              std::vector<int> accelerations = {});

 protected:
  void evaluate(Workspace& ws, double t, const double* z, Eigen::VectorXd& y) const override;
  void evaluateLinearColumns(Workspace& ws, double t, const double* z,
                             Eigen::MatrixXd& out) const override;

 private:
  static Columns columnsOf(const MultibodyEvaluator& e, ConstraintLevel level,
                           const std::vector<int>& accelerations);
  KinematicConstraintFunction(MultibodyEvaluator&& evaluator, int numInputs, ConstraintLevel level,
                              const std::vector<int>& accelerations, Columns columns);

  ConstraintLevel level_;
  std::vector<int> accelerations_;
};

/// The Hermite–Simpson velocity correction at a midpoint (theory guide: q̄ = hermite(q, u) +
/// G(q̄)ᵀ γ̄): y = G(q)ᵀ γ (n_I rows, one per q_I), for OcpProblem::setMidpointCorrection on the q
/// states. Exact in γ, central differences in q.
class VelocityCorrectionFunction : public SimbodyFunction {
 public:
  /// `corrections`: the γ columns (one per constraint row).
  VelocityCorrectionFunction(MultibodyEvaluator evaluator, int numInputs,
                             std::vector<int> corrections);

 protected:
  void evaluate(Workspace& ws, double t, const double* z, Eigen::VectorXd& y) const override;
  void evaluateLinearColumns(Workspace& ws, double t, const double* z,
                             Eigen::MatrixXd& out) const override;

 private:
  VelocityCorrectionFunction(MultibodyEvaluator&& evaluator, int numInputs,
                             const std::vector<int>& corrections, std::vector<int> q);
  std::vector<int> corrections_;
};

}  // namespace musco

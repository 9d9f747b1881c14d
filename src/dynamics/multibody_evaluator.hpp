#pragma once
// The state of a Simbody model at one grid point's variables z, shared by the multibody OCP
// functions (explicit dynamics, implicit residual): where q_I, u_I and the CoordinateActuator
// controls sit in z, and the applied generalized forces they produce,
//   Q(q, x) = Σ_a x_a F_a C_I(q)ᵀ e_{c(a)}                          (n_I)
// with F_a the optimal force, C_I the coupling matrix (model/forward_dynamics.hpp), plus, when
// set, the DeGrooteFregly2016 muscles' Σ_m r_{I,m} F_T,m (dynamics/muscle_forces.hpp), and the
// model's holonomic constraints φ, G, Ġu (dynamics/point_on_line.hpp). Q is affine in the
// "force columns": the actuator controls x_a, then each muscle's linear variable (F̃T compliant,
// a rigid), with exact directions ∂Q/∂z_c (calcForceDirection). Not thread safe: an owner
// evaluating on several threads gives each its own clone() (common/workspace_pool.hpp).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "dynamics/muscle_forces.hpp"
#include "dynamics/point_on_line.hpp"
#include "model/forward_dynamics.hpp"

namespace musco {

class AppliedLoads;
class BodyMassParameters;

/// Which second derivatives the functions built on an evaluator give an exact Hessian (issue 12
/// item 4; `[solver] hessian` in docs/solve.md):
///   Differenced  every pair that can be nonzero; those with a q or u column by second
///                differences through Simbody (hessian = "exact");
///   Omitted      only the pairs without a differenced (q, u) column: the exact part
///                (hessian = "exact-analytic"). Where the constraints fix q and u (kinematics
///                tracked tightly), the reduced Hessian in the remaining directions (muscle
///                states, controls) is still exact, at a fraction of the cost; elsewhere it is a
///                Gauss–Newton-like approximation that Ipopt's inertia correction keeps usable.
enum class DifferencedCurvature { Differenced, Omitted };

struct CoordinateActuation {
  int coordinate = -1;      ///< ModelSpec coordinate index
  double optimalForce = 1;  ///< N·m or N per unit control
  int column = -1;          ///< the control's column in z
};

struct MultibodyColumns {
  std::vector<int> q, u;  ///< per independent coordinate, its value's and speed's column in z
  /// Explicit dynamics only: the output rows of q̇_i and u̇_i (= the states' order in the
  /// problem). Empty: q̇ in rows 0..n−1, u̇ in rows n..2n−1.
  std::vector<int> qdotRows, udotRows;
};

class MultibodyEvaluator {
 public:
  /// Throws Error when the columns do not match the independent coordinates or an actuator's
  /// column or coordinate is out of range (numInputs: the size of z).
  MultibodyEvaluator(const SimbodyModel& model, std::vector<int> independent,
                     const Eigen::VectorXd& lockedValues, int numInputs, MultibodyColumns columns,
                     std::vector<CoordinateActuation> actuators, const AppliedLoads* loads,
                     std::vector<PointOnLine> constraints = {});

  MultibodyEvaluator(MultibodyEvaluator&&) = default;
  /// The same evaluator on workspaces of its own (muscles and body masses included): equal
  /// results at equal inputs, whatever either has evaluated before.
  MultibodyEvaluator clone() const;

  int numIndependent() const { return n_; }
  /// External loads make the functions depend on time.
  bool dependsOnTime() const { return hasLoads_; }
  const MultibodyColumns& columns() const { return columns_; }
  const std::vector<CoordinateActuation>& actuators() const { return actuators_; }
  const std::string& coordinateName(int j) const;
  ForwardDynamics& forwardDynamics() { return *fd_; }

  /// Body masses as parameters (dynamics/body_mass_parameters.hpp), for the implicit residual;
  /// their state follows setState. Built on the same model, coordinates, locks and loads.
  void setBodyMasses(std::shared_ptr<BodyMassParameters> masses) { masses_ = std::move(masses); }
  BodyMassParameters* bodyMasses() const { return masses_.get(); }

  void setDifferencedCurvature(DifferencedCurvature c) { curvature_ = c; }
  DifferencedCurvature differencedCurvature() const { return curvature_; }

  /// Adds muscles to the applied forces (the geometry must outlive this). Throws Error as
  /// MuscleForces does.
  void setMuscles(const MuscleGeometry& geometry, std::vector<MuscleActuation> muscles);
  const MuscleForces* muscles() const { return muscles_.get(); }
  /// The columns Q is affine in: actuator controls, then the muscles' linear variables.
  const std::vector<int>& forceColumns() const { return forceColumns_; }
  /// ∂Q/∂z[forceColumns()[k]] at the state last set.
  const Eigen::VectorXd& calcForceDirection(int k);

  /// Sets q_I, u_I from z (and evaluates the muscle paths there; their moment arms only if
  /// `withMomentArms`: see MuscleForces::setState).
  void setState(double t, const double* z, bool withMomentArms = true);
  /// Q(q, x) at the state last set.
  const Eigen::VectorXd& calcAppliedForces(const double* z);
  /// F_a C_Iᵀ e_{c(a)} at the state last set (∂Q/∂x_a).
  const Eigen::VectorXd& calcActuatorDirection(int a);

  int numConstraintRows() const { return numConstraintRows_; }
  /// φ, G and Ġ u_I at the state last set.
  const Eigen::VectorXd& calcConstraintErrors();
  const Eigen::MatrixXd& calcConstraintJacobian();
  const Eigen::VectorXd& calcConstraintBias();

 private:
  const SimbodyModel& model_;
  MultibodyColumns columns_;
  std::vector<CoordinateActuation> actuators_;
  const MuscleGeometry* geometry_ = nullptr;  // of muscles_, for clone()
  std::unique_ptr<MuscleForces> muscles_;
  std::vector<int> forceColumns_;
  int numInputs_;
  int n_;
  std::unique_ptr<ForwardDynamics> fd_;
  Eigen::VectorXd q_, u_, Q_, direction_, phi_, bias_;
  Eigen::MatrixXd G_;
  std::vector<PointOnLine> constraints_;
  int numConstraintRows_ = 0;
  bool hasLoads_ = false;
  std::shared_ptr<BodyMassParameters> masses_;
  DifferencedCurvature curvature_ = DifferencedCurvature::Differenced;
};

}  // namespace musco

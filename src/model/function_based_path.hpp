#pragma once
// One muscle's OpenSim FunctionBasedPath (OpenSim 4.5, Simulation/Model/FunctionBasedPath) whose
// functions are MultivariatePolynomialFunctions (signal/multivariate_polynomial.hpp): with
// x_i = q(coordinates[i]) and ẋ_i = u(coordinates[i]) (a welded argument is frozen at its
// default-pose value, ẋ_i = 0),
//
//   lMT(q)      = P(x)                                          (m)
//   g = ∂l/∂q   g_c = Σ_{i: coordinates[i] = c} ∂P/∂x_i,  0 for every other coordinate
//   r_i         = −∂P/∂x_i, or R_i(x) where the file gives moment_arm_functions R
//   τ           τ_c = Σ_{i: coordinates[i] = c} r_i: the generalized force of a unit tension
//               (OpenSim applies r_i to coordinate i: computeMomentArm, produceForces)
//   r           = Cᵀ τ (m, or dimensionless for translations), C the coordinate coupling of
//               BodyKinematics; = −Cᵀ g without moment_arm_functions, where the unit-tension and
//               length-derivative moment arms of geometry_batch.hpp coincide
//   l̇MT(q, u)   = −Σ_i r_i ẋ_i (= g·u without moment_arm_functions), or S(x, ẋ) where the file
//               gives a lengthening_speed_function S (arguments: the d values, then the d speeds)
//   H = ∂²l/∂q² H_cd = Σ_{i→c, j→d} ∂²P/∂x_i∂x_j  (numCoordinates × numCoordinates)
// Exact, closed form; no state, so one path serves any number of threads.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "model/body_kinematics.hpp"
#include "signal/multivariate_polynomial.hpp"

namespace musco {

class FunctionBasedPath {
 public:
  /// Throws InputError (naming spec.origin) for a malformed polynomial or coordinate index.
  FunctionBasedPath(const ModelSpec& model, const FunctionBasedPathSpec& spec,
                    const std::string& name);

  const std::string& name() const { return name_; }
  int numCoordinates() const { return numCoordinates_; }
  const MultivariatePolynomial& polynomial() const { return polynomial_; }
  const FunctionBasedPathSpec& spec() const { return spec_; }

  /// l(q); q has numCoordinates entries (ModelSpec order).
  double calcLength(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// l(q) and g = ∂l/∂q (size numCoordinates).
  double calcLengthGradient(const Eigen::Ref<const Eigen::VectorXd>& q,
                            Eigen::Ref<Eigen::VectorXd> gradient) const;
  /// l(q), g and H = ∂²l/∂q² (numCoordinates × numCoordinates).
  double calcLengthHessian(const Eigen::Ref<const Eigen::VectorXd>& q,
                           Eigen::Ref<Eigen::VectorXd> gradient,
                           Eigen::Ref<Eigen::MatrixXd> hessian) const;

  struct Workspace {
    Eigen::VectorXd x, dPdx, r, state;  ///< state: (x, ẋ) for a lengthening_speed_function
    Eigen::VectorXd unitTensionForce;   ///< τ (size numCoordinates) of the last calcFrame
  };
  Workspace makeWorkspace() const;
  /// At the state of `kin`: returns l, sets `speed` and ws.unitTensionForce = τ (the moment arms
  /// are then r = Cᵀ τ). Allocates nothing.
  double calcFrame(const BodyKinematics& kin, Workspace& ws, double& speed) const;

 private:
  /// x from q (frozen values for welded arguments).
  void calcArguments(const Eigen::Ref<const Eigen::VectorXd>& q,
                     Eigen::Ref<Eigen::VectorXd> x) const;

  std::string name_;
  int numCoordinates_ = 0;
  FunctionBasedPathSpec spec_;
  MultivariatePolynomial polynomial_;
  std::vector<MultivariatePolynomial> momentArms_;  ///< empty, or one per argument
  std::optional<MultivariatePolynomial> speed_;
};

}  // namespace musco

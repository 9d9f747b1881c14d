#pragma once
// The systems the SUNDIALS wrappers integrate, with exact dense Jacobians:
//   explicit ODE (CVODES):     ẏ = f(t, y),          J = ∂f/∂y                 (n × n)
//   implicit DAE (IDAS):   F(t, y, ẏ) = 0,           J = ∂F/∂y + c_j ∂F/∂ẏ     (n × n)
// where c_j is the scalar IDAS passes (the BDF coefficient α/h). A function returns false when
// its values are not finite or cannot be computed at this point (SUNDIALS then retries with a
// smaller step); exceptions are caught by the integrator and end the integration with their
// message. Implementations must be usable from one thread at a time per integrator.
#include <Eigen/Core>

#include "verify/verify_export.hpp"

namespace musco {

class MUSCO_VERIFY_API ExplicitOdeSystem {
 public:
  virtual ~ExplicitOdeSystem();
  virtual int numStates() const = 0;
  virtual bool calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                              Eigen::Ref<Eigen::VectorXd> ydot) const = 0;
  /// `jacobian` arrives zeroed.
  virtual bool calcJacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                            Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;
};

class MUSCO_VERIFY_API ImplicitDaeSystem {
 public:
  virtual ~ImplicitDaeSystem();
  virtual int numStates() const = 0;
  virtual bool calcResidual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const Eigen::Ref<const Eigen::VectorXd>& ydot,
                            Eigen::Ref<Eigen::VectorXd> residual) const = 0;
  /// ∂F/∂y + cj·∂F/∂ẏ; `jacobian` arrives zeroed.
  virtual bool calcJacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const Eigen::Ref<const Eigen::VectorXd>& ydot,
                            Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;
};

}  // namespace musco

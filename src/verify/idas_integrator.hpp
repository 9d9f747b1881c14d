#pragma once
// IDAS (SUNDIALS 6.4) on an ImplicitDaeSystem:  F(t, y, ẏ) = 0,  y(t0) = y0,  ẏ(t0) = ẏ0.
// Variable-order BDF (orders 1–5); the corrector's Newton iteration solves
//   (∂F/∂y + c_j ∂F/∂ẏ) δ = −F   with the system's exact Jacobian and SUNDIALS' dense LU.
// (y0, ẏ0) must be consistent, F(t0, y0, ẏ0) = 0 (IDAS does not correct them here: the
// caller knows how to solve its own equations; initialize() reports the residual norm).
// Every component is treated as differential (IDASetId all ones) and in the error test.
// advanceTo(t) uses t as the stop time, as CvodesIntegrator does.
#include <Eigen/Core>
#include <memory>
#include <string>

#include "verify/integrator_settings.hpp"
#include "verify/ode_system.hpp"
#include "verify/verify_export.hpp"

namespace musco {

class MUSCO_VERIFY_API IdasIntegrator {
 public:
  /// `system` must outlive the integrator.
  IdasIntegrator(const ImplicitDaeSystem& system, const IntegratorTolerances& tolerances = {});
  ~IdasIntegrator();
  IdasIntegrator(const IdasIntegrator&) = delete;
  IdasIntegrator& operator=(const IdasIntegrator&) = delete;

  /// Starts (or restarts, keeping the statistics) at (t0, y0, ẏ0); returns ‖F(t0, y0, ẏ0)‖∞.
  /// Throws Error on a size mismatch or when F cannot be evaluated there.
  double initialize(double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& ydot0);
  /// Integrates to t > getTime(). False when IDAS fails; getFailure() says why.
  bool advanceTo(double t);
  double getTime() const;
  const Eigen::VectorXd& getState() const;
  const Eigen::VectorXd& getStateDerivative() const;
  IntegratorStatistics getStatistics() const;
  const std::string& getFailure() const;

  struct Impl;  // the SUNDIALS objects; opaque outside idas_integrator.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace musco

#pragma once
// CVODES (SUNDIALS 6.4) on an ExplicitOdeSystem:  ẏ = f(t, y),  y(t0) = y0.
// Variable-order BDF (orders 1–5) with a Newton iteration whose linear systems
//   (I − γ J) δ = r,   J = ∂f/∂y from the system (exact, never difference quotients),
// are solved by SUNDIALS' dense LU. advanceTo(t) sets t as the stop time, so the state is the
// integrator's own solution at t, not an interpolant, and no step crosses t (inputs that are
// piecewise smooth between output times stay smooth within every step).
// The SUNDIALS objects are private to libmusco_verify.so (platform.md trap 2).
#include <Eigen/Core>
#include <memory>
#include <string>

#include "verify/integrator_settings.hpp"
#include "verify/ode_system.hpp"
#include "verify/verify_export.hpp"

namespace musco {

class MUSCO_VERIFY_API CvodesIntegrator {
 public:
  /// `system` must outlive the integrator.
  CvodesIntegrator(const ExplicitOdeSystem& system, const IntegratorTolerances& tolerances = {});
  ~CvodesIntegrator();
  CvodesIntegrator(const CvodesIntegrator&) = delete;
  CvodesIntegrator& operator=(const CvodesIntegrator&) = delete;

  /// Starts (or restarts, keeping the statistics) at (t0, y0). Throws Error on a size mismatch.
  void initialize(double t0, const Eigen::VectorXd& y0);
  /// Integrates to t > getTime(). False when CVODES fails; getFailure() says why and the state
  /// stays at the last time reached.
  bool advanceTo(double t);
  double getTime() const;
  const Eigen::VectorXd& getState() const;
  /// Counters since construction (over every initialize()).
  IntegratorStatistics getStatistics() const;
  const std::string& getFailure() const;

  struct Impl;  // the SUNDIALS objects; opaque outside cvodes_integrator.cpp

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace musco

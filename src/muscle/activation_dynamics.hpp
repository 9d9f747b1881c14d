#pragma once
// Activation dynamics of the DeGrooteFregly2016 muscle (De Groote et al. 2016, Ann Biomed Eng
// 44:2922, eq. (1)–(2) of the supplement, with OpenSim's tanh smoothing of the switch between
// activation and deactivation; ../shared/docs/muscle-model.md §Activation dynamics):
//   f = ½·tanh(b·(e − a)),  z = 0.5 + 1.5·a,
//   ȧ = [ (f + ½)/(τa·z) + (½ − f)·z/τd ]·(e − a)          (1/s)
// e excitation, a activation (dimensionless), τa, τd time constants (s), b smoothing (−).
// Each muscle owns its ActivationDynamics: τa, τd and b are never shared between muscles.
//
// Derivatives: with respect to the variables (e, a) in that order, exact (by hand in
// calcDerivativeWithPartials; `calc` is also a template, so Dual2 gives the same numbers):
//   gradient (∂ȧ/∂e, ∂ȧ/∂a), Hessian [∂²ȧ/∂e², ∂²ȧ/∂e∂a; ∂²ȧ/∂a∂e, ∂²ȧ/∂a²].
#include <Eigen/Core>
#include <string>

#include "muscle/dual.hpp"

namespace musco {

class ActivationDynamics {
 public:
  /// Defaults of DeGrooteFregly2016Muscle: τa = 0.015 s, τd = 0.060 s, b = 0.1.
  ActivationDynamics() = default;
  /// Throws InputError (naming `owner`) unless τa > 0, τd > 0 and b > 0.
  ActivationDynamics(double activationTimeConstant, double deactivationTimeConstant,
                     double smoothing, const std::string& owner = {});

  template <class T>
  T calc(const T& excitation, const T& activation) const {
    using std::tanh;
    const T diff = excitation - activation;
    const T f = 0.5 * tanh(smoothing_ * diff);
    const T z = 0.5 + 1.5 * activation;
    return ((f + 0.5) / (tauA_ * z) + (0.5 - f) * z * (1.0 / tauD_)) * diff;
  }

  /// ȧ(e, a) (1/s).
  double calcDerivative(double excitation, double activation) const {
    return calc(excitation, activation);
  }
  /// ȧ with its gradient and Hessian in (e, a). Allocation-free.
  void calcDerivativeWithPartials(double excitation, double activation, double& value,
                                  Eigen::Vector2d& gradient, Eigen::Matrix2d& hessian) const;

  double getActivationTimeConstant() const { return tauA_; }
  double getDeactivationTimeConstant() const { return tauD_; }
  double getSmoothing() const { return smoothing_; }

 private:
  double tauA_ = 0.015, tauD_ = 0.060, smoothing_ = 0.1;
};

}  // namespace musco

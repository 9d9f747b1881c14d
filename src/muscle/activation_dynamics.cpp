#include "muscle/activation_dynamics.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {
namespace {
void requirePositive(double value, const char* property, const std::string& owner) {
  if (!(value > 0.0))
    throw InputError(fmt::format("muscle '{}': {} must be > 0 (got {})", owner, property, value));
}
}  // namespace

ActivationDynamics::ActivationDynamics(double activationTimeConstant,
                                       double deactivationTimeConstant, double smoothing,
                                       const std::string& owner)
    : tauA_(activationTimeConstant), tauD_(deactivationTimeConstant), smoothing_(smoothing) {
  requirePositive(tauA_, "activation_time_constant", owner);
  requirePositive(tauD_, "deactivation_time_constant", owner);
  requirePositive(smoothing_, "activation_dynamics_smoothing", owner);
}

void ActivationDynamics::calcDerivativeWithPartials(double excitation, double activation,
                                                    double& value, Eigen::Vector2d& gradient,
                                                    Eigen::Matrix2d& hessian) const {
  using D = Dual2<2>;
  const D r = calc(D::variable(excitation, 0), D::variable(activation, 1));
  value = r.v;
  gradient << r.g[0], r.g[1];
  hessian << r.h[0], r.h[1], r.h[2], r.h[3];
}

}  // namespace musco

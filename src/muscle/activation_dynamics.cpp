#include "muscle/activation_dynamics.hpp"

#include <fmt/format.h>

#include <cmath>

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

void ActivationDynamics::calcDerivativeWithPartials(double e, double a, double& value,
                                                    Eigen::Vector2d& gradient,
                                                    Eigen::Matrix2d& hessian) const {
  // By hand (the Dual2 route costs five times as much): with d = e − a, z = 0.5 + 1.5a,
  // ȧ = g(d, z) = h(d, z)·d, h = (f + ½)/(τa z) + (½ − f)·z/τd, f = ½·tanh(b d):
  //   f_d = ½ b (1 − t²), f_dd = −b² t (1 − t²)            (t = tanh(b d))
  //   h_d = f_d·k, h_dd = f_dd·k  with k = 1/(τa z) − z/τd
  //   h_z = −(f + ½)/(τa z²) + (½ − f)/τd,  h_dz = −f_d·(1/(τa z²) + 1/τd),
  //   h_zz = 2 (f + ½)/(τa z³)
  //   g_d = h + h_d d, g_z = h_z d, g_dd = 2 h_d + h_dd d, g_dz = h_z + h_dz d, g_zz = h_zz d
  // and (d, z) is linear in (e, a): ∂/∂e = ∂/∂d, ∂/∂a = −∂/∂d + 1.5 ∂/∂z.
  const double d = e - a, z = 0.5 + 1.5 * a;
  const double t = std::tanh(smoothing_ * d), s = 1.0 - t * t;
  const double f = 0.5 * t, fd = 0.5 * smoothing_ * s, fdd = -smoothing_ * smoothing_ * t * s;
  const double ra = 1.0 / (tauA_ * z), rd = 1.0 / tauD_;
  const double k = ra - z * rd;
  const double h = (f + 0.5) * ra + (0.5 - f) * z * rd;
  const double hd = fd * k, hdd = fdd * k;
  const double hz = -(f + 0.5) * ra / z + (0.5 - f) * rd;
  const double hdz = -fd * (ra / z + rd);
  const double hzz = 2.0 * (f + 0.5) * ra / (z * z);
  const double gd = h + hd * d, gz = hz * d;
  const double gdd = 2.0 * hd + hdd * d, gdz = hz + hdz * d, gzz = hzz * d;
  value = h * d;
  gradient << gd, -gd + 1.5 * gz;
  hessian(0, 0) = gdd;
  hessian(0, 1) = hessian(1, 0) = -gdd + 1.5 * gdz;
  hessian(1, 1) = gdd - 3.0 * gdz + 2.25 * gzz;
}

}  // namespace musco

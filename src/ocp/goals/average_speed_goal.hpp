#pragma once
// Average speed of one coordinate over the phase (Moco's MocoAverageSpeedGoal, for a coordinate
// instead of the centre of mass), as the residual
//   r(z_0, z_N) = (q_N − q_0) / D − v,      D = T − t_0,   T = z_N[c_T] (free t_f) or t_f
// with q the coordinate's value column, v the desired speed (m/s or rad/s) and c_T the
// "final_time" parameter column when the final time is free. As an endpoint constraint r = 0;
// as a cost r² (ocp/squared_residual.hpp). Inputs [z_0 | z_N] (2 n_z). With Δ = q_N − q_0:
//   ∂r/∂q_N = 1/D,   ∂r/∂q_0 = −1/D,   ∂r/∂T = −Δ/D²
//   ∂²r/∂q_N∂T = −1/D²,   ∂²r/∂q_0∂T = 1/D²,   ∂²r/∂T² = 2Δ/D³,   ∂²r/∂q² = 0
// (with a fixed final time r is affine and its Hessian empty).
#include <string>

#include "ocp/ocp_function.hpp"

namespace musco {

class AverageSpeedGoal : public OcpFunction {
 public:
  /// `value`: q's column in z; `finalTimeColumn`: c_T in z, or −1 when the final time is fixed
  /// at `finalTime`. Throws musco::Error for a column out of range or a fixed t_f ≤ t_0.
  AverageSpeedGoal(std::string name, int numPointVariables, int value, double speed,
                   double initialTime, int finalTimeColumn, double finalTime = 0);

  bool dependsOnTime() const override { return false; }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  double duration(const double* z) const { return (time_ >= 0 ? z[time_] : tf_) - t0_; }

  int initial_, final_, time_;  // q_0, q_N and T in [z_0 | z_N] (time_ −1: fixed)
  double speed_, t0_, tf_;
};

}  // namespace musco

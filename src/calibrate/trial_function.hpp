#pragma once
// One trial's function inside a multi-trial problem (calibrate/calibration_problem.hpp). The
// trials sit side by side in one grid-point vector Z (each trial's states, then controls, …)
// on a common normalised grid τ ∈ [0, 1] with the same number of points; trial i's own vector
// z_i is the gather z_i[j] = Z[c_i(j)], and its time is t = t0_i + τ T_i (T_i its window):
//   y(Z; k) = s · f_i(z_i; k, t_i(k)),   ∂y/∂Z_{c(j)} = s ∂f_i/∂z_j,
//   ∇²_Z(Σ w_r y_r) at (c(a), c(b)) = s ∇²_z(Σ w_r f_r) at (a, b)
// with s = T_i for dynamics and cost integrands (dx/dτ = T_i dx/dt, ∫ L dt = T_i ∫ L dτ) and
// s = 1 for path and endpoint functions. An endpoint function (grid −1) takes [Z_0 | Z_N] and
// gathers [z_0 | z_N]. c must be strictly increasing (it is: kinds keep their order), so a
// lower-triangle entry stays one. The gather buffer is per thread, grown once.
#include <memory>
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

class TrialFunction : public OcpFunction {
 public:
  /// Named "<trial>:<inner's name>" (the objective's terms name their trial). `columns`: c_i,
  /// one entry per input of a grid-point function of the trial (for an endpoint
  /// function, per input of one of its two halves); `globalPointVariables`: the size of Z;
  /// `trialTimes`: the trial's grid times t_i(k). Throws musco::Error for a size mismatch or a
  /// column map that is not increasing.
  TrialFunction(const std::string& trial, std::shared_ptr<const OcpFunction> inner,
                std::vector<int> columns, int globalPointVariables, bool endpoint, double scale,
                std::vector<double> trialTimes);

  bool dependsOnTime() const override { return inner_->dependsOnTime(); }
  std::string getOutputName(int i) const override { return inner_->getOutputName(i); }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  const double* gather(const double* z) const;
  PointContext trialContext(const PointContext& ctx) const;

  std::shared_ptr<const OcpFunction> inner_;
  std::vector<int> map_;  ///< per inner input: its column in the global input
  double scale_;
  std::vector<double> times_;
};

}  // namespace musco

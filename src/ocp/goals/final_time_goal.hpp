#pragma once
// The final time as a cost (Moco's MocoFinalTimeGoal): J = t_f − t_0 = ∫_{t_0}^{t_f} 1 dt, an
// integrand of constant 1. With a free final time the transcription scales it by
// (t_f − t_0)/(t_f,guess − t_0), which makes the sum of its quadrature exactly t_f − t_0. Inputs:
// the n_z point variables (none used); output: 1. Jacobian and Hessian empty.
#include "ocp/ocp_function.hpp"

namespace musco {

class FinalTimeGoal : public OcpFunction {
 public:
  explicit FinalTimeGoal(int numPointVariables) : OcpFunction("final_time", numPointVariables, 1) {
    setSparsity({}, {});
  }
  bool dependsOnTime() const override { return false; }
  void calc(const PointContext&, const double*, double* values) const override { values[0] = 1.0; }
  void calcJacobian(const PointContext&, const double*, double*) const override {}
  void calcHessian(const PointContext&, const double*, const double*, double*) const override {}
};

}  // namespace musco

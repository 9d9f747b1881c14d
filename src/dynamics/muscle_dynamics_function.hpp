#pragma once
// The dynamics ẋ = f(z) of the muscle redundancy problem, one row per state in state order:
//   ȧ_m = f_act,m(e_m, a_m)          activation dynamics (muscle/activation_dynamics.hpp)
//   dF̃T_m/dt = ζ_m                   implicit tendon dynamics (linear)
// Jacobian: ∂ȧ_m/∂e_m, ∂ȧ_m/∂a_m, ∂(dF̃T_m/dt)/∂ζ_m = 1.
// Hessian: the 2×2 block of each ȧ_m in (e_m, a_m); nothing for the linear rows.
#include <vector>

#include "dynamics/muscle_layout.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class MuscleDynamicsFunction : public OcpFunction {
 public:
  MuscleDynamicsFunction(const std::vector<DeGrooteFregly2016Muscle>& muscles,
                         const MuscleLayout& layout);

  bool dependsOnTime() const override { return false; }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  struct ActivationRow {
    const ActivationDynamics* dynamics;
    int row, excitation, activation;
    bool excitationAboveActivation;  // column order, for the lower-triangle Hessian entries
  };
  struct DerivativeRow {
    int row, derivative;
  };
  std::vector<ActivationRow> activation_;
  std::vector<DerivativeRow> derivative_;
};

}  // namespace musco

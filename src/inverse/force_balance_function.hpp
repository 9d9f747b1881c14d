#pragma once
// The force balance of the prescribed-kinematics problem (problem.md §1 item 2), one row per
// balanced coordinate e at grid point k:
//   c_e(z; k) = Σ_m r_em(k)·F_T,m(z) + Σ_a g_ea(k)·x_a − τ_net,e(k) = 0          (N·m or N)
//   F_T,m = Fmax,m·F̃T_m                      (compliant tendon)
//   F_T,m = s_m(k)·a_m + o_m(k)              (rigid tendon: affine in a, kinematics only)
// Affine in z, so the Hessian is zero and the Jacobian is constant per grid point:
//   ∂c_e/∂F̃T_m = r_em·Fmax,m,  ∂c_e/∂a_m = r_em·s_m,  ∂c_e/∂x_a = g_ea.
// Sparsity: a muscle enters row e only if its moment arm about e is nonzero at some grid point,
// an actuator only if its gain is (the union over the grid, so the pattern is fixed).
#include <vector>

#include "dynamics/muscle_layout.hpp"
#include "inverse/muscle_redundancy_data.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class ForceBalanceFunction : public OcpFunction {
 public:
  /// Precomputes every grid point's coefficients (the rigid-tendon force coefficients from the
  /// muscle lengths and speeds) so evaluation is a sparse dot product.
  ForceBalanceFunction(const std::vector<DeGrooteFregly2016Muscle>& muscles,
                       const MuscleLayout& layout, const MuscleRedundancyData& data);

  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext&, const double*, const double*, double*) const override {}
  std::string getOutputName(int i) const override { return coordinateNames_[i]; }
  /// The balance is linear in z with per-grid coefficients: an entry vanishes where its
  /// coefficient is exactly zero (a moment arm or a rigid tendon's force slope of 0 there).
  bool jacobianEntryVanishesAt(int grid, int entry) const override {
    return coefficients_[static_cast<size_t>(grid) * numEntries_ + entry] == 0.0;
  }

 private:
  std::vector<std::string> coordinateNames_;  // per output
  std::vector<int> rows_, cols_;              // per Jacobian entry
  std::vector<double> coefficients_;          // G × entries, row-major by grid point
  std::vector<double> offsets_;               // G × E: Σ_m r·o_m − τ_net
  int numEntries_ = 0;
};

}  // namespace musco

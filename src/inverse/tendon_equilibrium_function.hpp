#pragma once
// The implicit tendon-compliance path constraint (muscle-model.md "Forces"), one row per
// compliant muscle m at mesh point k, with lMT, vMT of that point:
//   R_m(a_m, F̃T_m, ζ_m; k) = F̃T_m − (a·f_L·f_V + f_PE + β·ṽM)·cos α = 0      (−)
// Jacobian: ∂R/∂(a, F̃T, ζ); Hessian: the 3×3 block of each R_m in (a, F̃T, ζ), exact
// (muscle/degroote_fregly_muscle.hpp, forward-mode duals).
#include <vector>

#include "inverse/muscle_layout.hpp"
#include "inverse/muscle_redundancy_data.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

class TendonEquilibriumFunction : public OcpFunction {
 public:
  TendonEquilibriumFunction(const std::vector<DeGrooteFregly2016Muscle>& muscles,
                            const MuscleLayout& layout, const MuscleRedundancyData& data);

  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  struct Row {
    const DeGrooteFregly2016Muscle* muscle;
    int muscleIndex;
    int cols[3];       // a, F̃T, ζ
    int hessian[3][3];  // position of (i, j) in this row's 6 lower-triangle entries
  };
  std::vector<Row> rows_;
  const MuscleRedundancyData& data_;
};

}  // namespace musco

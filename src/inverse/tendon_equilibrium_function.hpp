#pragma once
// The implicit tendon-compliance path constraint (muscle-model.md "Forces"), one row per
// compliant muscle m at grid point k, with lMT, vMT of that point, expressed in newtons:
//   c_m(a_m, F̃T_m, ζ_m; k) = Fmax,m·R_m,
//   R_m = F̃T_m − (a·f_L·f_V + f_PE + β·ṽM)·cos α                              (−)
// Why newtons: Ipopt's constraint tolerance then bounds |tendon force − fiber force along the
// tendon| in N, like the force balance rows (N·m), instead of a normalized residual whose
// tolerance would allow 1e-4·Fmax ≈ 0.1 N of imbalance.
// Jacobian: Fmax·∂R/∂(a, F̃T, ζ); Hessian: Fmax times the 3×3 block of each R_m, exact
// (muscle/degroote_fregly_muscle.hpp, forward-mode duals).
#include <vector>

#include "dynamics/muscle_layout.hpp"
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
  std::string getOutputName(int i) const override { return rows_[i].muscle->getName(); }

 private:
  struct Row {
    const DeGrooteFregly2016Muscle* muscle;
    int muscleIndex;
    double scale;       // Fmax (N)
    int cols[3];        // a, F̃T, ζ
    int hessian[3][3];  // position of (i, j) in this row's 6 lower-triangle entries
  };
  void calcPartials(const PointContext& ctx, const double* z, const Row& row,
                    Eigen::Vector3d& gradient, Eigen::Matrix3d& hessian) const;

  std::vector<Row> rows_;
  const MuscleRedundancyData& data_;
};

}  // namespace musco

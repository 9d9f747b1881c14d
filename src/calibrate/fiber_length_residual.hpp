#pragma once
// Fiber-length targets of one trial of a calibration (measured fiber lengths, e.g. ultrasound;
// docs/calibrate.md), as a residual per target muscle m at grid point k:
//   r_m(F̃T_m, λo_m, λs_m, kT_m; k) = (lM(F̃T_m, θ_m; lMT_m(t_k)) − L_m(t_k)) / lopt₀,m
// lM as in muscle/degroote_fregly_parameter_partials.hpp (compliant tendons), L the target on
// the grid; normalised by the nominal optimal fiber length, so the residual is in optimal fiber
// lengths like the excitations' units of the EMG term. The calibration adds
// W T_i ∫ Σ_m r_m² dτ through ocp/squared_residual.hpp. Inputs: the multi-trial grid-point vector
// Z (trial_function.hpp). Jacobian and Hessian exact (forward-mode Dual2).
#include <vector>

#include "calibrate/calibrated_tendon_equilibrium.hpp"
#include "dynamics/muscle_layout.hpp"
#include "inverse/muscle_redundancy_data.hpp"
#include "ocp/dense_row_block.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

struct FiberLengthTarget {
  int muscle = 0;              ///< index into the trial's muscles
  std::vector<double> values;  ///< L_m at every grid point (m)
};

class FiberLengthResidual : public OcpFunction {
 public:
  /// Named "<trial>:fiber length tracking". Throws InputError when a target muscle has a rigid
  /// tendon.
  FiberLengthResidual(const std::string& trial,
                      const std::vector<DeGrooteFregly2016Muscle>& muscles,
                      const MuscleLayout& layout, const MuscleRedundancyData& data,
                      const std::vector<int>& columns,
                      const std::vector<MuscleParameterColumns>& parameters,
                      std::vector<FiberLengthTarget> targets, int globalPointVariables);

  std::string getOutputName(int i) const override { return rows_[i].muscle->getName(); }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  struct Row {
    const DeGrooteFregly2016Muscle* muscle;
    int muscleIndex;
    double scale;            // 1 / lopt₀
    DenseRowBlock<4> block;  // Z columns of (F̃T, λo, λs, kT); −1: constant
    MuscleParameterValues nominal;
    std::vector<double> target;
  };
  FiberLengthPartials partials(const PointContext& ctx, const double* z, const Row& row) const;

  std::vector<Row> rows_;
  const MuscleRedundancyData& data_;
};

}  // namespace musco

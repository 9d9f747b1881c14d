#pragma once
// The implicit tendon-equilibrium path constraint of one trial of a calibration, with the
// muscle parameters as variables (inverse/tendon_equilibrium_function.hpp without them):
//   c_m(a_m, F̃T_m, ζ_m, λo_m, λs_m, kT_m; k) = Fmax,m · R_m        (N, one row per compliant m)
// R_m as in muscle/degroote_fregly_parameter_partials.hpp (lopt = λo lopt₀, lTs = λs lTs₀, kT
// the tendon stiffness), at the trial's lMT, vMT of grid point k. A muscle that is not
// calibrated keeps θ = (1, 1, its kT) as constants, so at the nominal θ every row equals the
// inverse's own. Inputs: the multi-trial grid-point vector Z (trial_function.hpp); the
// variables of muscle m are Z[c(col)] and its parameters Z[parameter columns] (−1: constant).
// Jacobian: Fmax ∂R/∂y over the present columns y; Hessian: Fmax times the exact 6×6 block
// (forward-mode Dual2), lower triangle.
#include <array>
#include <vector>

#include "dynamics/muscle_layout.hpp"
#include "inverse/muscle_redundancy_data.hpp"
#include "muscle/degroote_fregly_parameter_partials.hpp"
#include "ocp/dense_row_block.hpp"
#include "ocp/ocp_function.hpp"

namespace musco {

/// Z's columns of one muscle's calibration parameters (λo, λs, kT); −1: not estimated.
using MuscleParameterColumns = std::array<int, 3>;

/// θ at a grid point: z[column] where a parameter is a variable (column ≥ 0), else `nominal`'s.
/// `columns` points at the three columns of (λo, λs, kT).
inline MuscleParameterValues parametersAt(const double* z, const int* columns,
                                          MuscleParameterValues nominal) {
  if (columns[0] >= 0) nominal.optimalFiberLengthScale = z[columns[0]];
  if (columns[1] >= 0) nominal.tendonSlackLengthScale = z[columns[1]];
  if (columns[2] >= 0) nominal.tendonStiffness = z[columns[2]];
  return nominal;
}

class CalibratedTendonEquilibriumFunction : public OcpFunction {
 public:
  /// Named "<trial>:tendon equilibrium". `columns`: the trial's column map (its z index → Z
  /// index); `parameters`: per muscle of the trial. Throws InputError when a calibrated muscle
  /// has a rigid tendon.
  CalibratedTendonEquilibriumFunction(const std::string& trial,
                                      const std::vector<DeGrooteFregly2016Muscle>& muscles,
                                      const MuscleLayout& layout, const MuscleRedundancyData& data,
                                      const std::vector<int>& columns,
                                      const std::vector<MuscleParameterColumns>& parameters,
                                      int globalPointVariables);

  bool dependsOnTime() const override { return true; }
  std::string getOutputName(int i) const override { return rows_[i].muscle->getName(); }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  struct Row {
    const DeGrooteFregly2016Muscle* muscle;
    int muscleIndex;
    double scale;                   // Fmax (N)
    DenseRowBlock<6> block;         // Z columns of (a, F̃T, ζ, λo, λs, kT); −1: constant
    MuscleParameterValues nominal;  // θ where a parameter is constant
  };
  CompliantResidualPartials partials(const PointContext& ctx, const double* z,
                                     const Row& row) const;

  std::vector<Row> rows_;
  const MuscleRedundancyData& data_;
};

}  // namespace musco

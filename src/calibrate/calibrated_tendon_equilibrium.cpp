#include "calibrate/calibrated_tendon_equilibrium.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"

namespace musco {
namespace {

int countCompliant(const MuscleLayout& layout) {
  return static_cast<int>(
      std::count_if(layout.muscles.begin(), layout.muscles.end(),
                    [](const MuscleColumns& c) { return c.normTendonForce >= 0; }));
}

}  // namespace

CalibratedTendonEquilibriumFunction::CalibratedTendonEquilibriumFunction(
    const std::string& trial, const std::vector<DeGrooteFregly2016Muscle>& muscles,
    const MuscleLayout& layout, const MuscleRedundancyData& data, const std::vector<int>& columns,
    const std::vector<MuscleParameterColumns>& parameters, int globalPointVariables)
    : OcpFunction(trial + ":tendon equilibrium", globalPointVariables, countCompliant(layout)),
      data_(data) {
  MUSCO_ASSERT(parameters.size() == muscles.size() && layout.muscles.size() == muscles.size());
  SparsityPattern jacobian;
  LowerTriangleBuilder hessian;
  for (size_t m = 0; m < muscles.size(); ++m) {
    const MuscleColumns& c = layout.muscles[m];
    if (c.normTendonForce < 0) {
      if (std::any_of(parameters[m].begin(), parameters[m].end(), [](int p) { return p >= 0; }))
        throw InputError(fmt::format(
            "muscle '{}' is calibrated but has a rigid tendon: calibration needs compliant "
            "tendons (tendon = \"implicit\")",
            muscles[m].getName()));
      continue;
    }
    Row row{&muscles[m], static_cast<int>(m), muscles[m].getMaxIsometricForce(), {}, {}};
    row.nominal = nominalParameterValues(muscles[m]);
    row.block.cols = {
        columns[c.activation], columns[c.normTendonForce], columns[c.tendonForceDerivative],
        parameters[m][0],      parameters[m][1],           parameters[m][2]};
    row.block.declare(static_cast<int>(rows_.size()), jacobian, hessian);
    rows_.push_back(row);
  }
  setSparsity(std::move(jacobian), hessian.pattern());
}

CompliantResidualPartials CalibratedTendonEquilibriumFunction::partials(const PointContext& ctx,
                                                                        const double* z,
                                                                        const Row& row) const {
  const MuscleParameterValues theta = parametersAt(z, &row.block.cols[3], row.nominal);
  return calcEquilibriumResidualParameterPartials(
      *row.muscle, data_.muscleLengths(ctx.grid, row.muscleIndex),
      data_.muscleSpeeds(ctx.grid, row.muscleIndex), z[row.block.cols[0]], z[row.block.cols[1]],
      z[row.block.cols[2]], theta);
}

void CalibratedTendonEquilibriumFunction::calc(const PointContext& ctx, const double* z,
                                               double* values) const {
  for (size_t r = 0; r < rows_.size(); ++r)
    values[r] = rows_[r].scale * partials(ctx, z, rows_[r]).value;
}

void CalibratedTendonEquilibriumFunction::calcJacobian(const PointContext& ctx, const double* z,
                                                       double* jacobian) const {
  for (const Row& row : rows_)
    row.block.scatterJacobian(partials(ctx, z, row).gradient, row.scale, jacobian);
}

void CalibratedTendonEquilibriumFunction::calcHessian(const PointContext& ctx, const double* z,
                                                      const double* weights,
                                                      double* hessian) const {
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  for (size_t r = 0; r < rows_.size(); ++r)
    rows_[r].block.addHessian(partials(ctx, z, rows_[r]).hessian, rows_[r].scale * weights[r],
                              hessian);
}

}  // namespace musco

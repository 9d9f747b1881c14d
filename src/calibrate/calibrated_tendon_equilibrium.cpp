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
    const std::vector<DeGrooteFregly2016Muscle>& muscles, const MuscleLayout& layout,
    const MuscleRedundancyData& data, const std::vector<int>& columns,
    const std::vector<MuscleParameterColumns>& parameters, int globalPointVariables)
    : OcpFunction("tendon equilibrium", globalPointVariables, countCompliant(layout)), data_(data) {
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
    Row row{&muscles[m], static_cast<int>(m), muscles[m].getMaxIsometricForce(), {}, {}, 0, {}};
    row.nominal = nominalParameterValues(muscles[m]);
    row.cols = {columns[c.activation], columns[c.normTendonForce], columns[c.tendonForceDerivative],
                parameters[m][0],      parameters[m][1],           parameters[m][2]};
    const int r = static_cast<int>(rows_.size());
    row.jacobianBegin = static_cast<int>(jacobian.size());
    for (int i = 0; i < 6; ++i)
      if (row.cols[i] >= 0) jacobian.push_back({r, row.cols[i]});
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        row.hessian[i][j] =
            row.cols[i] >= 0 && row.cols[j] >= 0 && j <= i ? hessian(row.cols[i], row.cols[j]) : -1;
    rows_.push_back(row);
  }
  setSparsity(std::move(jacobian), hessian.pattern());
}

CompliantResidualPartials CalibratedTendonEquilibriumFunction::partials(const PointContext& ctx,
                                                                        const double* z,
                                                                        const Row& row) const {
  MuscleParameterValues theta = row.nominal;
  if (row.cols[3] >= 0) theta.optimalFiberLengthScale = z[row.cols[3]];
  if (row.cols[4] >= 0) theta.tendonSlackLengthScale = z[row.cols[4]];
  if (row.cols[5] >= 0) theta.tendonStiffness = z[row.cols[5]];
  return calcEquilibriumResidualParameterPartials(
      *row.muscle, data_.muscleLengths(ctx.grid, row.muscleIndex),
      data_.muscleSpeeds(ctx.grid, row.muscleIndex), z[row.cols[0]], z[row.cols[1]], z[row.cols[2]],
      theta);
}

void CalibratedTendonEquilibriumFunction::calc(const PointContext& ctx, const double* z,
                                               double* values) const {
  for (size_t r = 0; r < rows_.size(); ++r)
    values[r] = rows_[r].scale * partials(ctx, z, rows_[r]).value;
}

void CalibratedTendonEquilibriumFunction::calcJacobian(const PointContext& ctx, const double* z,
                                                       double* jacobian) const {
  for (const Row& row : rows_) {
    const CompliantResidualPartials p = partials(ctx, z, row);
    int n = row.jacobianBegin;
    for (int i = 0; i < 6; ++i)
      if (row.cols[i] >= 0) jacobian[n++] = row.scale * p.gradient[i];
  }
}

void CalibratedTendonEquilibriumFunction::calcHessian(const PointContext& ctx, const double* z,
                                                      const double* weights,
                                                      double* hessian) const {
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const CompliantResidualPartials p = partials(ctx, z, row);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j <= i; ++j)
        if (row.hessian[i][j] >= 0)
          hessian[row.hessian[i][j]] += row.scale * weights[r] * p.hessian(i, j);
  }
}

}  // namespace musco

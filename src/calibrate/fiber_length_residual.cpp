#include "calibrate/fiber_length_residual.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"

namespace musco {

FiberLengthResidual::FiberLengthResidual(const std::vector<DeGrooteFregly2016Muscle>& muscles,
                                         const MuscleLayout& layout,
                                         const MuscleRedundancyData& data,
                                         const std::vector<int>& columns,
                                         const std::vector<MuscleParameterColumns>& parameters,
                                         std::vector<FiberLengthTarget> targets,
                                         int globalPointVariables)
    : OcpFunction("fiber length tracking", globalPointVariables, static_cast<int>(targets.size())),
      data_(data) {
  SparsityPattern jacobian;
  LowerTriangleBuilder hessian;
  for (FiberLengthTarget& t : targets) {
    const DeGrooteFregly2016Muscle& m = muscles[t.muscle];
    const MuscleColumns& c = layout.muscles[t.muscle];
    if (c.normTendonForce < 0)
      throw InputError(fmt::format(
          "fiber-length target of muscle '{}': its tendon is rigid (tendon = \"implicit\")",
          m.getName()));
    MUSCO_ASSERT(static_cast<int>(t.values.size()) == data.numGridPoints());
    Row row{&m, t.muscle, 1.0 / m.getParameters().optimalFiberLength, {}, {}, 0, {}, {}};
    row.nominal = nominalParameterValues(m);
    row.cols = {columns[c.normTendonForce], parameters[t.muscle][0], parameters[t.muscle][1],
                parameters[t.muscle][2]};
    const int r = static_cast<int>(rows_.size());
    row.jacobianBegin = static_cast<int>(jacobian.size());
    for (int i = 0; i < 4; ++i)
      if (row.cols[i] >= 0) jacobian.push_back({r, row.cols[i]});
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        row.hessian[i][j] =
            row.cols[i] >= 0 && row.cols[j] >= 0 && j <= i ? hessian(row.cols[i], row.cols[j]) : -1;
    row.target = std::move(t.values);
    rows_.push_back(std::move(row));
  }
  setSparsity(std::move(jacobian), hessian.pattern());
}

FiberLengthPartials FiberLengthResidual::partials(const PointContext& ctx, const double* z,
                                                  const Row& row) const {
  MuscleParameterValues theta = row.nominal;
  if (row.cols[1] >= 0) theta.optimalFiberLengthScale = z[row.cols[1]];
  if (row.cols[2] >= 0) theta.tendonSlackLengthScale = z[row.cols[2]];
  if (row.cols[3] >= 0) theta.tendonStiffness = z[row.cols[3]];
  return calcFiberLengthParameterPartials(
      *row.muscle, data_.muscleLengths(ctx.grid, row.muscleIndex), z[row.cols[0]], theta);
}

void FiberLengthResidual::calc(const PointContext& ctx, const double* z, double* values) const {
  for (size_t r = 0; r < rows_.size(); ++r)
    values[r] = rows_[r].scale * (partials(ctx, z, rows_[r]).value - rows_[r].target[ctx.grid]);
}

void FiberLengthResidual::calcJacobian(const PointContext& ctx, const double* z,
                                       double* jacobian) const {
  for (const Row& row : rows_) {
    const FiberLengthPartials p = partials(ctx, z, row);
    int n = row.jacobianBegin;
    for (int i = 0; i < 4; ++i)
      if (row.cols[i] >= 0) jacobian[n++] = row.scale * p.gradient[i];
  }
}

void FiberLengthResidual::calcHessian(const PointContext& ctx, const double* z,
                                      const double* weights, double* hessian) const {
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const FiberLengthPartials p = partials(ctx, z, row);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j <= i; ++j)
        if (row.hessian[i][j] >= 0)
          hessian[row.hessian[i][j]] += row.scale * weights[r] * p.hessian(i, j);
  }
}

}  // namespace musco

#include "calibrate/fiber_length_residual.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common/error.hpp"

namespace musco {

FiberLengthResidual::FiberLengthResidual(
    const std::string& trial, const std::vector<DeGrooteFregly2016Muscle>& muscles,
    const MuscleLayout& layout, const MuscleRedundancyData& data, const std::vector<int>& columns,
    const std::vector<MuscleParameterColumns>& parameters, std::vector<FiberLengthTarget> targets,
    int globalPointVariables)
    : OcpFunction(trial + ":fiber length tracking", globalPointVariables,
                  static_cast<int>(targets.size())),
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
    Row row{&m, t.muscle, 1.0 / m.getParameters().optimalFiberLength, {}, {}, {}};
    row.nominal = nominalParameterValues(m);
    row.block.cols = {columns[c.normTendonForce], parameters[t.muscle][0], parameters[t.muscle][1],
                      parameters[t.muscle][2]};
    row.block.declare(static_cast<int>(rows_.size()), jacobian, hessian);
    row.target = std::move(t.values);
    rows_.push_back(std::move(row));
  }
  setSparsity(std::move(jacobian), hessian.pattern());
}

FiberLengthPartials FiberLengthResidual::partials(const PointContext& ctx, const double* z,
                                                  const Row& row) const {
  const MuscleParameterValues theta = parametersAt(z, &row.block.cols[1], row.nominal);
  return calcFiberLengthParameterPartials(
      *row.muscle, data_.muscleLengths(ctx.grid, row.muscleIndex), z[row.block.cols[0]], theta);
}

void FiberLengthResidual::calc(const PointContext& ctx, const double* z, double* values) const {
  for (size_t r = 0; r < rows_.size(); ++r)
    values[r] = rows_[r].scale * (partials(ctx, z, rows_[r]).value - rows_[r].target[ctx.grid]);
}

void FiberLengthResidual::calcJacobian(const PointContext& ctx, const double* z,
                                       double* jacobian) const {
  for (const Row& row : rows_)
    row.block.scatterJacobian(partials(ctx, z, row).gradient, row.scale, jacobian);
}

void FiberLengthResidual::calcHessian(const PointContext& ctx, const double* z,
                                      const double* weights, double* hessian) const {
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  for (size_t r = 0; r < rows_.size(); ++r)
    rows_[r].block.addHessian(partials(ctx, z, rows_[r]).hessian, rows_[r].scale * weights[r],
                              hessian);
}

}  // namespace musco

#include "ocp/goals/scaled_tracking_residual.hpp"

#include "common/error.hpp"

namespace musco {

ScaledTrackingResidual::ScaledTrackingResidual(std::string name, int numInputs,
                                               std::vector<int> columns,
                                               std::vector<int> scaleColumns,
                                               Eigen::MatrixXd reference,
                                               std::vector<std::string> rowNames)
    : OcpFunction(std::move(name), numInputs, static_cast<int>(columns.size())),
      columns_(std::move(columns)),
      scaleColumns_(std::move(scaleColumns)),
      reference_(std::move(reference)),
      rowNames_(std::move(rowNames)) {
  const auto m = static_cast<Eigen::Index>(columns_.size());
  if (scaleColumns_.size() != columns_.size() || reference_.cols() != m || reference_.rows() < 1 ||
      (!rowNames_.empty() && rowNames_.size() != columns_.size()))
    throw Error("scaled tracking '" + getName() +
                "': columns, scale columns, reference columns and row names differ in number, "
                "or no reference rows");
  if (!reference_.allFinite())
    throw Error("scaled tracking '" + getName() + "': the reference is not finite");
  SparsityPattern jacobian;
  for (size_t j = 0; j < columns_.size(); ++j) {
    if (columns_[j] == scaleColumns_[j])
      throw Error("scaled tracking '" + getName() + "': a tracked column is its own scale");
    jacobian.push_back({static_cast<int>(j), columns_[j]});
    jacobian.push_back({static_cast<int>(j), scaleColumns_[j]});
  }
  setSparsity(std::move(jacobian), {});  // validates the columns
}

std::string ScaledTrackingResidual::getOutputName(int i) const {
  return rowNames_.empty() ? OcpFunction::getOutputName(i) : rowNames_[i];
}

void ScaledTrackingResidual::calc(const PointContext& ctx, const double* z, double* values) const {
  MUSCO_ASSERT(ctx.grid >= 0 && ctx.grid < reference_.rows());
  for (size_t j = 0; j < columns_.size(); ++j)
    values[j] =
        z[columns_[j]] - z[scaleColumns_[j]] * reference_(ctx.grid, static_cast<Eigen::Index>(j));
}

void ScaledTrackingResidual::calcJacobian(const PointContext& ctx, const double*,
                                          double* jacobian) const {
  MUSCO_ASSERT(ctx.grid >= 0 && ctx.grid < reference_.rows());
  for (size_t j = 0; j < columns_.size(); ++j) {
    jacobian[2 * j] = 1.0;
    jacobian[2 * j + 1] = -reference_(ctx.grid, static_cast<Eigen::Index>(j));
  }
}

void ScaledTrackingResidual::calcHessian(const PointContext&, const double*, const double*,
                                         double*) const {}

}  // namespace musco

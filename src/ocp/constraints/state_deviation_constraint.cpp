#include "ocp/constraints/state_deviation_constraint.hpp"

#include "common/error.hpp"

namespace musco {

StateDeviationConstraint::StateDeviationConstraint(std::string name, int numInputs,
                                                   std::vector<int> columns,
                                                   Eigen::MatrixXd reference,
                                                   std::vector<std::string> names)
    : OcpFunction(std::move(name), numInputs, static_cast<int>(columns.size())),
      columns_(std::move(columns)),
      reference_(std::move(reference)),
      names_(std::move(names)) {
  if (reference_.cols() != static_cast<Eigen::Index>(columns_.size()) || reference_.rows() < 1 ||
      names_.size() != columns_.size())
    throw Error("state deviation '" + getName() +
                "': columns, names and reference columns differ in number, or no reference rows");
  SparsityPattern jacobian;
  for (size_t j = 0; j < columns_.size(); ++j)
    jacobian.push_back({static_cast<int>(j), columns_[j]});
  setSparsity(std::move(jacobian), {});  // validates the columns
}

void StateDeviationConstraint::calc(const PointContext& ctx, const double* z,
                                    double* values) const {
  MUSCO_ASSERT(ctx.grid >= 0 && ctx.grid < reference_.rows());
  for (size_t j = 0; j < columns_.size(); ++j)
    values[j] = z[columns_[j]] - reference_(ctx.grid, static_cast<Eigen::Index>(j));
}

void StateDeviationConstraint::calcJacobian(const PointContext&, const double*,
                                            double* jacobian) const {
  for (size_t j = 0; j < columns_.size(); ++j) jacobian[j] = 1.0;
}

}  // namespace musco

#include "ocp/goals/state_tracking_goal.hpp"

#include "common/error.hpp"

namespace musco {

StateTrackingGoal::StateTrackingGoal(std::string name, int numInputs, std::vector<int> columns,
                                     std::vector<double> weights, Eigen::MatrixXd reference)
    : OcpFunction(std::move(name), numInputs, 1),
      columns_(std::move(columns)),
      weights_(std::move(weights)),
      reference_(std::move(reference)) {
  if (weights_.size() != columns_.size() ||
      reference_.cols() != static_cast<Eigen::Index>(columns_.size()) || reference_.rows() < 1)
    throw Error("state tracking goal '" + getName() +
                "': columns, weights and reference columns differ in number, or no reference rows");
  SparsityPattern jacobian, hessian;
  for (int c : columns_) {
    jacobian.push_back({0, c});
    hessian.push_back({c, c});
  }
  setSparsity(std::move(jacobian), std::move(hessian));  // validates the columns
}

void StateTrackingGoal::calc(const PointContext& ctx, const double* z, double* values) const {
  MUSCO_ASSERT(ctx.grid >= 0 && ctx.grid < reference_.rows());
  double sum = 0;
  for (size_t j = 0; j < columns_.size(); ++j) {
    const double d = z[columns_[j]] - reference_(ctx.grid, static_cast<Eigen::Index>(j));
    sum += weights_[j] * d * d;
  }
  values[0] = sum;
}

void StateTrackingGoal::calcJacobian(const PointContext& ctx, const double* z,
                                     double* jacobian) const {
  MUSCO_ASSERT(ctx.grid >= 0 && ctx.grid < reference_.rows());
  for (size_t j = 0; j < columns_.size(); ++j)
    jacobian[j] =
        2.0 * weights_[j] * (z[columns_[j]] - reference_(ctx.grid, static_cast<Eigen::Index>(j)));
}

void StateTrackingGoal::calcHessian(const PointContext&, const double*, const double* weights,
                                    double* hessian) const {
  for (size_t j = 0; j < columns_.size(); ++j) hessian[j] = 2.0 * weights_[j] * weights[0];
}

}  // namespace musco

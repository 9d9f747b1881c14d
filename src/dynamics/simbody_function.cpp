#include "dynamics/simbody_function.hpp"

#include <algorithm>

#include "dynamics/finite_differences.hpp"

namespace musco {

SimbodyFunction::SimbodyFunction(std::string name, int numInputs, int numOutputs,
                                 bool dependsOnTime, MultibodyEvaluator evaluator,
                                 std::vector<int> differenced, std::vector<int> linear)
    : OcpFunction(std::move(name), numInputs, numOutputs),
      dependsOnTime_(dependsOnTime),
      differenced_(std::move(differenced)),
      linear_(std::move(linear)),
      evaluator_(std::move(evaluator)) {
  y_.resize(numOutputs);
  plus_.resize(numOutputs);
  minus_.resize(numOutputs);
  differencedBlock_.resize(numOutputs, static_cast<Eigen::Index>(differenced_.size()));
  linearBlock_.resize(numOutputs, static_cast<Eigen::Index>(linear_.size()));
  z_.resize(numInputs);
}

void SimbodyFunction::calc(const PointContext& ctx, const double* z, double* values) const {
  std::lock_guard<std::mutex> lock(mutex_);
  evaluate(ctx.time, z, y_);
  std::copy(y_.data(), y_.data() + numOutputs(), values);
}

void SimbodyFunction::calcJacobian(const PointContext& ctx, const double* z,
                                   double* jacobian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::copy(z, z + numInputs(), z_.begin());
  internal::centralDifferences(
      z, z_, differenced_, plus_, minus_,
      [&](const double* zz, Eigen::VectorXd& out) { evaluate(ctx.time, zz, out); },
      differencedBlock_);
  evaluateLinearColumns(ctx.time, z, linearBlock_);
  const Eigen::Index nd = differencedBlock_.cols(), nl = linearBlock_.cols();
  for (int r = 0; r < numOutputs(); ++r) {
    double* row = jacobian + r * (nd + nl);
    for (Eigen::Index d = 0; d < nd; ++d) row[d] = differencedBlock_(r, d);
    for (Eigen::Index l = 0; l < nl; ++l) row[nd + l] = linearBlock_(r, l);
  }
}

void SimbodyFunction::calcHessian(const PointContext& ctx, const double* z, const double* weights,
                                  double* hessian) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::copy(z, z + numInputs(), z_.begin());
  const Eigen::Map<const Eigen::VectorXd> w(weights, numOutputs());
  internal::secondDifferences(
      z, z_, hessianPairs_,
      [&](const double* zz) {
        evaluate(ctx.time, zz, plus_);
        return w.dot(plus_);
      },
      hessian);
}

}  // namespace musco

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
      prototype_(std::move(evaluator)),
      pool_([this] {
        return makeEvaluatorWorkspace(prototype_, this->numInputs(), this->numOutputs(),
                                      static_cast<int>(differenced_.size()),
                                      static_cast<int>(linear_.size()), scratchSizes_);
      }) {}

void SimbodyFunction::calc(const PointContext& ctx, const double* z, double* values) const {
  auto ws = pool_.acquire();
  evaluate(*ws, ctx.time, z, ws->y);
  std::copy(ws->y.data(), ws->y.data() + numOutputs(), values);
}

void SimbodyFunction::calcJacobian(const PointContext& ctx, const double* z,
                                   double* jacobian) const {
  auto ws = pool_.acquire();
  std::copy(z, z + numInputs(), ws->z.begin());
  internal::centralDifferences(
      z, ws->z, differenced_, ws->plus, ws->minus,
      [&](const double* zz, Eigen::VectorXd& out) { evaluate(*ws, ctx.time, zz, out); }, ws->block);
  evaluateLinearColumns(*ws, ctx.time, z, ws->linearBlock);
  const Eigen::MatrixXd& differenced = ws->block;
  const Eigen::MatrixXd& linear = ws->linearBlock;
  const Eigen::Index nd = differenced.cols(), nl = linear.cols();
  for (int r = 0; r < numOutputs(); ++r) {
    double* row = jacobian + r * (nd + nl);
    for (Eigen::Index d = 0; d < nd; ++d) row[d] = differenced(r, d);
    for (Eigen::Index l = 0; l < nl; ++l) row[nd + l] = linear(r, l);
  }
}

void SimbodyFunction::calcHessian(const PointContext& ctx, const double* z, const double* weights,
                                  double* hessian) const {
  auto ws = pool_.acquire();
  std::copy(z, z + numInputs(), ws->z.begin());
  const Eigen::Map<const Eigen::VectorXd> w(weights, numOutputs());
  internal::secondDifferences(
      z, ws->z, hessianPairs_,
      [&](const double* zz) {
        evaluate(*ws, ctx.time, zz, ws->plus);
        return w.dot(ws->plus);
      },
      hessian);
}

}  // namespace musco

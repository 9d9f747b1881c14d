#include "ocp/time_scaled_function.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <vector>

#include "common/error.hpp"

namespace musco {

TimeScaledFunction::TimeScaledFunction(std::shared_ptr<const OcpFunction> inner,
                                       int finalTimeColumn, double initialTime,
                                       double referenceFinalTime)
    : OcpFunction(inner->getName(), inner->numInputs(), inner->numOutputs()),
      inner_(std::move(inner)),
      column_(finalTimeColumn),
      t0_(initialTime),
      reference_(referenceFinalTime - initialTime) {
  MUSCO_ASSERT(reference_ > 0 && column_ >= 0 && column_ < numInputs());
  SparsityPattern jacobian = inner_->getJacobianPattern();
  for (const SparsityEntry& e : jacobian)
    if (e.col == column_)
      throw Error(
          fmt::format("'{}' depends on the final time itself, which a free final time "
                      "does not allow",
                      getName()));
  for (int r = 0; r < numOutputs(); ++r) jacobian.push_back({r, column_});
  LowerTriangleBuilder at;
  for (const SparsityEntry& e : inner_->getHessianPattern())
    innerHessian_.push_back(at(e.row, e.col));
  for (const SparsityEntry& e : inner_->getJacobianPattern())
    crossHessian_.push_back(at(column_, e.col));
  setSparsity(std::move(jacobian), at.pattern());
}

void TimeScaledFunction::calc(const PointContext& ctx, const double* z, double* values) const {
  inner_->calc(ctx, z, values);
  const double s = scale(z);
  for (int r = 0; r < numOutputs(); ++r) values[r] *= s;
}

void TimeScaledFunction::calcJacobian(const PointContext& ctx, const double* z,
                                      double* jacobian) const {
  const size_t n = inner_->getJacobianPattern().size();
  inner_->calcJacobian(ctx, z, jacobian);
  const double s = scale(z);
  for (size_t i = 0; i < n; ++i) jacobian[i] *= s;
  inner_->calc(ctx, z, jacobian + n);  // the column of t_f: f_r / (t_f,ref − t_0)
  for (int r = 0; r < numOutputs(); ++r) jacobian[n + r] /= reference_;
}

void TimeScaledFunction::calcHessian(const PointContext& ctx, const double* z,
                                     const double* weights, double* hessian) const {
  thread_local std::vector<double> innerHessian, innerJacobian;
  const SparsityPattern& jp = inner_->getJacobianPattern();
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  if (!innerHessian_.empty()) {
    double* h = growScratch(innerHessian, innerHessian_.size());
    inner_->calcHessian(ctx, z, weights, h);
    const double s = scale(z);
    for (size_t i = 0; i < innerHessian_.size(); ++i) hessian[innerHessian_[i]] += s * h[i];
  }
  double* jac = growScratch(innerJacobian, jp.size());
  inner_->calcJacobian(ctx, z, jac);
  // Lower triangle: the cross term (c, j) appears once; for j = c it would be 2·∂f/∂z_c, but f
  // does not depend on z_c (checked in the constructor).
  for (size_t i = 0; i < jp.size(); ++i)
    hessian[crossHessian_[i]] += weights[jp[i].row] * jac[i] / reference_;
}

}  // namespace musco

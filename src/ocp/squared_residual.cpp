#include "ocp/squared_residual.hpp"

#include <algorithm>
#include <map>

#include "common/error.hpp"

namespace musco {

SquaredResidual::SquaredResidual(std::shared_ptr<const OcpFunction> residual,
                                 std::vector<double> weights)
    : OcpFunction(residual->getName(), residual->numInputs(), 1),
      residual_(std::move(residual)),
      weights_(std::move(weights)) {
  // The scratch buffers are per thread and per function, not per object: a nested
  // SquaredResidual would overwrite its outer one's.
  if (dynamic_cast<const SquaredResidual*>(residual_.get()))
    throw Error("squared residual '" + getName() + "': the residual is itself a squared residual");
  if (static_cast<int>(weights_.size()) != residual_->numOutputs())
    throw Error("squared residual '" + getName() + "': one weight per residual row expected");
  for (double w : weights_)
    if (!(w >= 0)) throw Error("squared residual '" + getName() + "': weights must be >= 0");
  const SparsityPattern& jp = residual_->getJacobianPattern();
  std::map<int, int> columns;
  SparsityPattern jacobian;
  for (const SparsityEntry& e : jp) {
    auto [it, inserted] = columns.try_emplace(e.col, static_cast<int>(jacobian.size()));
    if (inserted) jacobian.push_back({0, e.col});
    jacobianDestination_.push_back(it->second);
  }
  LowerTriangleBuilder at;
  for (const SparsityEntry& e : residual_->getHessianPattern())
    hessianDestination_.push_back(at(e.row, e.col));
  // Every pair of entries a ≤ b of one row: (J_a J_b) at (max, min) of their columns, once.
  for (size_t a = 0; a < jp.size(); ++a)
    for (size_t b = a; b < jp.size(); ++b)
      if (jp[a].row == jp[b].row)
        outer_.push_back(
            {at(jp[a].col, jp[b].col), static_cast<int>(a), static_cast<int>(b), jp[a].row});
  setSparsity(std::move(jacobian), at.pattern());
}

void SquaredResidual::calc(const PointContext& ctx, const double* z, double* values) const {
  thread_local std::vector<double> r;
  double* res = growScratch(r, weights_.size());
  residual_->calc(ctx, z, res);
  double sum = 0;
  for (size_t i = 0; i < weights_.size(); ++i) sum += weights_[i] * res[i] * res[i];
  values[0] = sum;
}

void SquaredResidual::calcJacobian(const PointContext& ctx, const double* z,
                                   double* jacobian) const {
  thread_local std::vector<double> r, j;
  const SparsityPattern& jp = residual_->getJacobianPattern();
  double* res = growScratch(r, weights_.size());
  double* jac = growScratch(j, jp.size());
  residual_->calc(ctx, z, res);
  residual_->calcJacobian(ctx, z, jac);
  std::fill(jacobian, jacobian + getJacobianPattern().size(), 0.0);
  for (size_t n = 0; n < jp.size(); ++n)
    jacobian[jacobianDestination_[n]] += 2 * weights_[jp[n].row] * res[jp[n].row] * jac[n];
}

void SquaredResidual::calcHessian(const PointContext& ctx, const double* z, const double* weights,
                                  double* hessian) const {
  thread_local std::vector<double> r, j, h, w;
  const SparsityPattern& jp = residual_->getJacobianPattern();
  const size_t m = weights_.size();
  double* res = growScratch(r, m);
  double* jac = growScratch(j, jp.size());
  double* inner = growScratch(w, m);
  residual_->calc(ctx, z, res);
  residual_->calcJacobian(ctx, z, jac);
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  for (const OuterTerm& t : outer_) {
    const double v = 2 * weights[0] * weights_[t.row] * jac[t.a] * jac[t.b];
    // Off-diagonal pairs of distinct entries stand for both (a, b) and (b, a) of ∇r ∇rᵀ, whose
    // lower-triangle entry is one: J_a J_b once. A diagonal (same column) pair is J_a² once.
    hessian[t.destination] += v;
  }
  if (hessianDestination_.empty()) return;
  for (size_t i = 0; i < m; ++i) inner[i] = 2 * weights[0] * weights_[i] * res[i];
  double* hh = growScratch(h, hessianDestination_.size());
  residual_->calcHessian(ctx, z, inner, hh);
  for (size_t n = 0; n < hessianDestination_.size(); ++n) hessian[hessianDestination_[n]] += hh[n];
}

}  // namespace musco

#include "calibrate/trial_function.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {
namespace {

int globalInputs(int pointVariables, bool endpoint) {
  return endpoint ? 2 * pointVariables : pointVariables;
}

}  // namespace

TrialFunction::TrialFunction(const std::string& trial, std::shared_ptr<const OcpFunction> inner,
                             std::vector<int> columns, int globalPointVariables, bool endpoint,
                             double scale, std::vector<double> trialTimes)
    : OcpFunction(trial + ":" + inner->getName(), globalInputs(globalPointVariables, endpoint),
                  inner->numOutputs()),
      inner_(std::move(inner)),
      scale_(scale),
      times_(std::move(trialTimes)) {
  const int halves = endpoint ? 2 : 1;
  if (static_cast<int>(columns.size()) * halves != inner_->numInputs())
    throw Error(fmt::format("trial function '{}': {} columns for {} inputs", getName(),
                            columns.size() * halves, inner_->numInputs()));
  for (size_t j = 1; j < columns.size(); ++j)
    if (columns[j] <= columns[j - 1])
      throw Error(fmt::format("trial function '{}': its column map is not increasing", getName()));
  if (!columns.empty() && (columns.front() < 0 || columns.back() >= globalPointVariables))
    throw Error(fmt::format("trial function '{}': a column outside the grid point", getName()));
  for (int h = 0; h < halves; ++h)
    for (int c : columns) map_.push_back(c + h * globalPointVariables);
  SparsityPattern jacobian, hessian;
  for (const SparsityEntry& e : inner_->getJacobianPattern())
    jacobian.push_back({e.row, map_[e.col]});
  for (const SparsityEntry& e : inner_->getHessianPattern())
    hessian.push_back({map_[e.row], map_[e.col]});
  setSparsity(std::move(jacobian), std::move(hessian));
}

const double* TrialFunction::gather(const double* z) const {
  thread_local std::vector<double> local;
  double* out = growScratch(local, map_.size());
  for (size_t j = 0; j < map_.size(); ++j) out[j] = z[map_[j]];
  return out;
}

PointContext TrialFunction::trialContext(const PointContext& ctx) const {
  PointContext c = ctx;
  if (ctx.grid >= 0 && ctx.grid < static_cast<int>(times_.size())) c.time = times_[ctx.grid];
  return c;
}

void TrialFunction::calc(const PointContext& ctx, const double* z, double* values) const {
  inner_->calc(trialContext(ctx), gather(z), values);
  if (scale_ != 1.0)
    for (int r = 0; r < numOutputs(); ++r) values[r] *= scale_;
}

void TrialFunction::calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const {
  inner_->calcJacobian(trialContext(ctx), gather(z), jacobian);
  if (scale_ != 1.0)
    for (size_t i = 0; i < getJacobianPattern().size(); ++i) jacobian[i] *= scale_;
}

void TrialFunction::calcHessian(const PointContext& ctx, const double* z, const double* weights,
                                double* hessian) const {
  inner_->calcHessian(trialContext(ctx), gather(z), weights, hessian);
  if (scale_ != 1.0)
    for (size_t i = 0; i < getHessianPattern().size(); ++i) hessian[i] *= scale_;
}

}  // namespace musco

#include "ocp/stacked_function.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "common/error.hpp"

namespace musco {

StackedFunction::StackedFunction(std::string name, int numOutputs, std::vector<Part> parts)
    : OcpFunction(name, parts.empty() ? 0 : parts.front().function->numInputs(), numOutputs),
      parts_(std::move(parts)),
      pool_([this] { return createBuffers(); }) {
  if (parts_.empty()) throw Error(fmt::format("{}: no function to stack", name));
  owner_.assign(numOutputs, {-1, -1});
  SparsityPattern jacobian, hessian;
  std::map<std::pair<int, int>, int> hessianEntry;
  for (size_t p = 0; p < parts_.size(); ++p) {
    const OcpFunction& f = *parts_[p].function;
    const std::vector<int>& rows = parts_[p].rows;
    if (f.numInputs() != numInputs())
      throw Error(fmt::format("{}: '{}' takes {} inputs, not {}", name, f.getName(), f.numInputs(),
                              numInputs()));
    if (static_cast<int>(rows.size()) != f.numOutputs())
      throw Error(fmt::format("{}: '{}' has {} outputs but {} row entries", name, f.getName(),
                              f.numOutputs(), rows.size()));
    for (int r = 0; r < f.numOutputs(); ++r) {
      if (rows[r] < 0) continue;
      if (rows[r] >= numOutputs || owner_[rows[r]].first >= 0)
        throw Error(
            fmt::format("{}: row {} of '{}' is out of range or taken", name, rows[r], f.getName()));
      owner_[rows[r]] = {static_cast<int>(p), r};
    }
    jacobianOffset_.push_back(jacobian.size());
    for (const SparsityEntry& e : f.getJacobianPattern()) {
      if (rows[e.row] < 0)
        throw Error(fmt::format("{}: '{}' has a derivative on its row {}, mapped to none", name,
                                f.getName(), e.row));
      jacobian.push_back({rows[e.row], e.col});
    }
    std::vector<int> slots;
    for (const SparsityEntry& e : f.getHessianPattern()) {
      auto it = hessianEntry.find({e.row, e.col});
      if (it == hessianEntry.end()) {
        it = hessianEntry.emplace(std::make_pair(e.row, e.col), int(hessian.size())).first;
        hessian.push_back(e);
      }
      slots.push_back(it->second);
    }
    hessianSlot_.push_back(std::move(slots));
    dependsOnTime_ = dependsOnTime_ || f.dependsOnTime();
  }
  for (int r = 0; r < numOutputs; ++r)
    if (owner_[r].first < 0) throw Error(fmt::format("{}: no function gives row {}", name, r));
  setSparsity(std::move(jacobian), std::move(hessian));
}

std::unique_ptr<StackedFunction::Buffers> StackedFunction::createBuffers() const {
  auto b = std::make_unique<Buffers>();
  for (const Part& part : parts_) {
    b->values.emplace_back(part.function->numOutputs());
    b->weights.emplace_back(part.function->numOutputs());
    b->hessians.emplace_back(part.function->getHessianPattern().size());
  }
  return b;
}

std::string StackedFunction::getOutputName(int i) const {
  const auto [p, r] = owner_[i];
  return parts_[p].function->getOutputName(r);
}

void StackedFunction::calc(const PointContext& ctx, const double* z, double* values) const {
  auto b = pool_.acquire();
  for (size_t p = 0; p < parts_.size(); ++p) parts_[p].function->calc(ctx, z, b->values[p].data());
  for (int i = 0; i < numOutputs(); ++i) values[i] = b->values[owner_[i].first][owner_[i].second];
}

void StackedFunction::calcJacobian(const PointContext& ctx, const double* z,
                                   double* jacobian) const {
  for (size_t p = 0; p < parts_.size(); ++p)
    parts_[p].function->calcJacobian(ctx, z, jacobian + jacobianOffset_[p]);
}

void StackedFunction::calcHessian(const PointContext& ctx, const double* z, const double* weights,
                                  double* hessian) const {
  auto b = pool_.acquire();
  std::fill(hessian, hessian + getHessianPattern().size(), 0.0);
  for (size_t p = 0; p < parts_.size(); ++p) {
    const std::vector<int>& rows = parts_[p].rows;
    std::vector<double>& w = b->weights[p];
    for (size_t r = 0; r < rows.size(); ++r) w[r] = rows[r] >= 0 ? weights[rows[r]] : 0;
    parts_[p].function->calcHessian(ctx, z, w.data(), b->hessians[p].data());
    for (size_t e = 0; e < hessianSlot_[p].size(); ++e)
      hessian[hessianSlot_[p][e]] += b->hessians[p][e];
  }
}

}  // namespace musco

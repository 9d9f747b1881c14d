#include "ocp/linear_function.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

LinearFunction::LinearFunction(std::string name, int numInputs, int numOutputs,
                               std::vector<LinearTerm> terms, std::vector<double> offset)
    : OcpFunction(std::move(name), numInputs, numOutputs),
      terms_(std::move(terms)),
      offset_(std::move(offset)) {
  if (offset_.empty()) offset_.assign(numOutputs, 0.0);
  if (static_cast<int>(offset_.size()) != numOutputs)
    throw Error(fmt::format("function '{}': offset has {} entries, expected {}", getName(),
                            offset_.size(), numOutputs));
  SparsityPattern jacobian;
  for (const LinearTerm& t : terms_) jacobian.push_back({t.row, t.col});
  setSparsity(std::move(jacobian), {});
}

void LinearFunction::calc(const PointContext&, const double* z, double* values) const {
  for (int r = 0; r < numOutputs(); ++r) values[r] = offset_[r];
  for (const LinearTerm& t : terms_) values[t.row] += t.coefficient * z[t.col];
}

void LinearFunction::calcJacobian(const PointContext&, const double*, double* jacobian) const {
  for (size_t k = 0; k < terms_.size(); ++k) jacobian[k] = terms_[k].coefficient;
}

}  // namespace musco

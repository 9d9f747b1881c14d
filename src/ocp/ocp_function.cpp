#include "ocp/ocp_function.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

OcpFunction::OcpFunction(std::string name, int numInputs, int numOutputs)
    : name_(std::move(name)), numInputs_(numInputs), numOutputs_(numOutputs) {
  if (numInputs < 0 || numOutputs < 0)
    throw Error(fmt::format("function '{}': negative size", name_));
}

void OcpFunction::setSparsity(SparsityPattern jacobian, SparsityPattern hessian) {
  std::string bad = checkPattern(jacobian, numOutputs_, numInputs_, false);
  if (!bad.empty()) throw Error(fmt::format("function '{}': Jacobian pattern: {}", name_, bad));
  bad = checkPattern(hessian, numInputs_, numInputs_, true);
  if (!bad.empty()) throw Error(fmt::format("function '{}': Hessian pattern: {}", name_, bad));
  jacobianPattern_ = std::move(jacobian);
  hessianPattern_ = std::move(hessian);
}

}  // namespace musco

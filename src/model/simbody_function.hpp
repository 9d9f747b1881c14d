#pragma once
// SimTK::Function adapters over FunctionSpec, for MobilizedBody::FunctionBased axes and
// Constraint::CoordinateCoupler. INTERNAL to src/model/*.cpp: includes Simbody (≈5 s per TU).
//
//   SpecFunction(f, n):    x ∈ R^n, n ∈ {0, 1}; value f(x_0) (f(0) when n = 0), derivatives
//                          d^k f/dx_0^k for any order k (0 for n = 0).
//   CouplerFunction(f, s): x = (q_i, q_d) ∈ R^2; value s·f(q_i) − q_d (zero on the constraint
//                          manifold, OpenSim's CoordinateCouplerConstraint), derivatives
//                          ∂^k/∂q_i^k = s·f^{(k)}(q_i), ∂/∂q_d = −1, all mixed ones 0.
#include <Simbody.h>

#include <string>

#include "io/model_spec.hpp"
#include "signal/function_eval.hpp"

namespace musco::internal {

class SpecFunction : public SimTK::Function {
 public:
  /// Throws musco::Error for a malformed spec (signal/function_eval); `what` names it.
  SpecFunction(const FunctionSpec& f, int numArguments, const std::string& what);
  double calcValue(const SimTK::Vector& x) const override;
  double calcDerivative(const SimTK::Array_<int>& derivComponents,
                        const SimTK::Vector& x) const override;
  using SimTK::Function::calcDerivative;
  int getArgumentSize() const override { return numArguments_; }
  int getMaxDerivativeOrder() const override { return 10; }
  SpecFunction* clone() const override { return new SpecFunction(*this); }

 private:
  CompiledFunction f_;
  int numArguments_;
};

class CouplerFunction : public SimTK::Function {
 public:
  CouplerFunction(const FunctionSpec& f, double scale, const std::string& what);
  double calcValue(const SimTK::Vector& x) const override;
  double calcDerivative(const SimTK::Array_<int>& derivComponents,
                        const SimTK::Vector& x) const override;
  using SimTK::Function::calcDerivative;
  int getArgumentSize() const override { return 2; }
  int getMaxDerivativeOrder() const override { return 10; }
  CouplerFunction* clone() const override { return new CouplerFunction(*this); }

 private:
  CompiledFunction f_;
  double scale_;
};

}  // namespace musco::internal

#include "model/simbody_function.hpp"

namespace musco::internal {

SpecFunction::SpecFunction(const FunctionSpec& f, int numArguments, const std::string& what)
    : f_(f, what), numArguments_(numArguments) {}

double SpecFunction::calcValue(const SimTK::Vector& x) const {
  return f_.calcValue(numArguments_ > 0 ? x[0] : 0.0);
}

double SpecFunction::calcDerivative(const SimTK::Array_<int>& derivComponents,
                                    const SimTK::Vector& x) const {
  if (numArguments_ == 0) return 0.0;
  return f_.calcDerivative(static_cast<int>(derivComponents.size()), x[0]);
}

CouplerFunction::CouplerFunction(const FunctionSpec& f, double scale, const std::string& what)
    : f_(f, what), scale_(scale) {}

double CouplerFunction::calcValue(const SimTK::Vector& x) const {
  return scale_ * f_.calcValue(x[0]) - x[1];
}

double CouplerFunction::calcDerivative(const SimTK::Array_<int>& derivComponents,
                                       const SimTK::Vector& x) const {
  int dependent = 0;
  for (int c : derivComponents) dependent += (c == 1);
  const int order = static_cast<int>(derivComponents.size());
  if (dependent == 0) return scale_ * f_.calcDerivative(order, x[0]);
  return (dependent == 1 && order == 1) ? -1.0 : 0.0;
}

}  // namespace musco::internal

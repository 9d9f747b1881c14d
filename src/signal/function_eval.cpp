#include "signal/function_eval.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

const char* typeName(FunctionSpec::Type t) {
  switch (t) {
    case FunctionSpec::Type::Constant:
      return "Constant";
    case FunctionSpec::Type::Linear:
      return "LinearFunction";
    case FunctionSpec::Type::SimmSpline:
      return "SimmSpline";
    case FunctionSpec::Type::NaturalCubicSpline:
      return "NaturalCubicSpline";
    case FunctionSpec::Type::GCVSpline:
      return "GCVSpline";
    case FunctionSpec::Type::PiecewiseLinear:
      return "PiecewiseLinearFunction";
    case FunctionSpec::Type::Polynomial:
      return "PolynomialFunction";
    case FunctionSpec::Type::Multiplier:
      return "MultiplierFunction";
  }
  return "Function";
}

// Derivative `order` of the polynomial Σ c_k x^{p−k} at x by Horner's rule on the
// differentiated coefficients: d^r/dx^r x^e = e!/(e−r)! x^{e−r}.
double polynomialDerivative(const std::vector<double>& c, int order, double x) {
  const int p = static_cast<int>(c.size()) - 1;
  double sum = 0.0;
  for (int k = 0; k <= p - order; ++k) {
    const int e = p - k;
    double factor = 1.0;
    for (int r = 0; r < order; ++r) factor *= e - r;
    sum = sum * x + factor * c[k];
  }
  return sum;
}

}  // namespace

CompiledFunction::CompiledFunction(const FunctionSpec& spec, const std::string& what) {
  build(spec, what);
}

void CompiledFunction::build(const FunctionSpec& spec, const std::string& what) {
  const std::string name =
      what.empty() ? typeName(spec.type) : what + " (" + typeName(spec.type) + ")";
  type_ = spec.type;
  switch (spec.type) {
    case FunctionSpec::Type::Constant:
      if (!std::isfinite(spec.value)) throw Error(fmt::format("{}: value is not finite", name));
      constant_ = spec.value;
      return;
    case FunctionSpec::Type::Linear:
      if (spec.coefficients.size() != 2)
        throw Error(fmt::format("{}: expected 2 coefficients (slope, intercept), got {}", name,
                                spec.coefficients.size()));
      polynomial_ = spec.coefficients;
      return;
    case FunctionSpec::Type::Polynomial:
      if (spec.coefficients.empty()) throw Error(fmt::format("{}: no coefficients", name));
      polynomial_ = spec.coefficients;
      return;
    case FunctionSpec::Type::SimmSpline:
      cubic_ = makeSimmSpline(spec.x, spec.y, name);
      return;
    case FunctionSpec::Type::NaturalCubicSpline:
      cubic_ = makeNaturalCubicSpline(spec.x, spec.y, name);
      return;
    case FunctionSpec::Type::PiecewiseLinear:
      cubic_ = makePiecewiseLinear(spec.x, spec.y, name);
      return;
    case FunctionSpec::Type::GCVSpline:
      gcv_ = GcvSpline(spec.degree, spec.x, spec.y, name);
      return;
    case FunctionSpec::Type::Multiplier:
      if (spec.inner.size() != 1)
        throw Error(fmt::format("{}: expected exactly one inner function, got {}", name,
                                spec.inner.size()));
      if (!std::isfinite(spec.scale)) throw Error(fmt::format("{}: scale is not finite", name));
      build(spec.inner[0], what);
      scale_ *= spec.scale;
      return;
  }
  throw Error(fmt::format("{}: unknown function type", name));
}

double CompiledFunction::calcDerivative(int order, double x) const {
  MUSCO_ASSERT(order >= 0);
  double f = 0.0;
  switch (type_) {
    case FunctionSpec::Type::Constant:
      f = order == 0 ? constant_ : 0.0;
      break;
    case FunctionSpec::Type::Linear:
    case FunctionSpec::Type::Polynomial:
      f = polynomialDerivative(polynomial_, order, x);
      break;
    case FunctionSpec::Type::SimmSpline:
    case FunctionSpec::Type::NaturalCubicSpline:
    case FunctionSpec::Type::PiecewiseLinear:
      f = cubic_.calcDerivative(order, x);
      break;
    case FunctionSpec::Type::GCVSpline:
      f = gcv_.calcDerivative(order, x);
      break;
    case FunctionSpec::Type::Multiplier:
      MUSCO_ASSERT(false);  // folded into the inner function by build()
  }
  return scale_ * f;
}

FunctionValue CompiledFunction::calc(double x) const {
  FunctionValue v;
  switch (type_) {
    case FunctionSpec::Type::SimmSpline:
    case FunctionSpec::Type::NaturalCubicSpline:
    case FunctionSpec::Type::PiecewiseLinear:
      cubic_.calc(x, v.value, v.d1, v.d2);
      v.value *= scale_;
      v.d1 *= scale_;
      v.d2 *= scale_;
      return v;
    default:
      v.value = calcDerivative(0, x);
      v.d1 = calcDerivative(1, x);
      v.d2 = calcDerivative(2, x);
      return v;
  }
}

FunctionSpec timeInterpolantSpec(const std::vector<double>& time, const std::vector<double>& y) {
  if (time.size() != y.size())
    throw InputError(fmt::format("interpolant: {} times but {} values", time.size(), y.size()));
  if (time.empty()) throw InputError("interpolant: no samples");
  FunctionSpec spec;
  if (time.size() == 1) {
    spec.type = FunctionSpec::Type::Constant;
    spec.value = y[0];
  } else {
    spec.type =
        time.size() >= 4 ? FunctionSpec::Type::GCVSpline : FunctionSpec::Type::PiecewiseLinear;
    spec.degree = 3;
    spec.x = time;
    spec.y = y;
  }
  return spec;
}

}  // namespace musco

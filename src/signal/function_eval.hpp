#pragma once
// Evaluation of OpenSim Functions (io/model_spec.hpp FunctionSpec): value f(x), f'(x), f''(x).
// Build once with compile(), evaluate many times without allocation.
//
//   Constant          f = v
//   Linear            f = a·x + b                       (coefficients {a, b})
//   SimmSpline        FMM cubic (piecewise_cubic.hpp; opensim-algorithms.md §0.1)
//   NaturalCubicSpline  C² cubic with f'' = 0 at the ends, same evaluation rules as SimmSpline
//   GCVSpline         interpolating natural spline of the spec's degree (spline.hpp, §0.2)
//   PiecewiseLinear   straight segments, linear extrapolation with the end slopes
//   Polynomial        f = Σ_k c_k x^{p−k}, coefficients c_0 … c_p highest order first
//   Multiplier        f = s · g(x); the scale multiplies every derivative too
//
// Units: those of the spec's x and y; derivative k is y / x^k.
#include <string>

#include "io/model_spec.hpp"
#include "signal/piecewise_cubic.hpp"
#include "signal/spline.hpp"

namespace musco {

struct FunctionValue {
  double value = 0.0, d1 = 0.0, d2 = 0.0;
};

class CompiledFunction {
 public:
  CompiledFunction() = default;  ///< Constant 0
  /// Throws musco::Error for malformed specs (sizes, knot order, degree vs knot count, a
  /// Multiplier without exactly one inner function); `what` names the function in messages.
  explicit CompiledFunction(const FunctionSpec& spec, const std::string& what = "");

  FunctionSpec::Type type() const { return type_; }  ///< the innermost type for Multiplier
  double scale() const { return scale_; }            ///< product of Multiplier scales

  double calcValue(double x) const { return calcDerivative(0, x); }
  /// order ≥ 0 (0 = value).
  double calcDerivative(int order, double x) const;
  FunctionValue calc(double x) const;

 private:
  void build(const FunctionSpec& spec, const std::string& what);

  FunctionSpec::Type type_ = FunctionSpec::Type::Constant;
  double scale_ = 1.0;
  double constant_ = 0.0;
  std::vector<double> polynomial_;  ///< Linear (a, b) and Polynomial, highest order first
  PiecewiseCubic cubic_;            ///< SimmSpline, NaturalCubicSpline, PiecewiseLinear
  GcvSpline gcv_;
};

inline CompiledFunction compile(const FunctionSpec& spec, const std::string& what = "") {
  return CompiledFunction(spec, what);
}

/// The interpolant OpenSim's ExternalForce uses for a GRF column over its N rows
/// (opensim-algorithms.md §4): N ≥ 4 GCVSpline of degree 3 (variance 0), N = 2 or 3
/// PiecewiseLinear, N = 1 Constant. Throws InputError if N = 0 or sizes differ.
FunctionSpec timeInterpolantSpec(const std::vector<double>& time, const std::vector<double>& y);

}  // namespace musco

#include "signal/function_eval.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "finite_difference.hpp"

using namespace musco;
using Type = FunctionSpec::Type;

namespace {

FunctionSpec knots(Type type, std::vector<double> x, std::vector<double> y, int degree = 5) {
  FunctionSpec s;
  s.type = type;
  s.x = std::move(x);
  s.y = std::move(y);
  s.degree = degree;
  return s;
}

FunctionSpec coefficients(Type type, std::vector<double> c) {
  FunctionSpec s;
  s.type = type;
  s.coefficients = std::move(c);
  return s;
}

FunctionSpec multiplier(double scale, FunctionSpec inner) {
  FunctionSpec s;
  s.type = Type::Multiplier;
  s.scale = scale;
  s.inner.push_back(std::move(inner));
  return s;
}

// A knee-translation-like SimmSpline (knots in rad, values in m).
const std::vector<double> kKneeX{-2.0944,   -1.74533, -1.39626, -1.0472,  -0.698132, -0.349066,
                                 -0.174533, 0.197344, 0.337395, 0.490178, 1.52146,   2.0944};
const std::vector<double> kKneeY{-0.0032, 0.00179,   0.00411,   0.0041,    0.00212,   -0.001,
                                 -0.0031, -0.005227, -0.005435, -0.005574, -0.005435, -0.00525};

}  // namespace

TEST(FunctionEval, ConstantLinearPolynomial) {
  FunctionSpec c;
  c.value = 2.5;
  const CompiledFunction constant = compile(c);
  EXPECT_EQ(constant.calcValue(7.0), 2.5);
  EXPECT_EQ(constant.calcDerivative(1, 7.0), 0.0);

  const CompiledFunction linear = compile(coefficients(Type::Linear, {-1.0, 0.5}));
  EXPECT_EQ(linear.calcValue(2.0), -1.5);
  EXPECT_EQ(linear.calcDerivative(1, 2.0), -1.0);
  EXPECT_EQ(linear.calcDerivative(2, 2.0), 0.0);

  // Highest order first: 2x³ − 3x + 1.
  const CompiledFunction poly = compile(coefficients(Type::Polynomial, {2, 0, -3, 1}));
  const FunctionValue v = poly.calc(1.5);
  EXPECT_DOUBLE_EQ(v.value, 2 * 3.375 - 4.5 + 1);
  EXPECT_DOUBLE_EQ(v.d1, 6 * 2.25 - 3);
  EXPECT_DOUBLE_EQ(v.d2, 12 * 1.5);
  EXPECT_DOUBLE_EQ(poly.calcDerivative(3, 1.5), 12.0);
  EXPECT_EQ(poly.calcDerivative(4, 1.5), 0.0);
}

TEST(FunctionEval, MultiplierScalesValueAndDerivatives) {
  const FunctionSpec inner = knots(Type::SimmSpline, kKneeX, kKneeY);
  const CompiledFunction plain = compile(inner);
  const CompiledFunction scaled = compile(multiplier(1.2, multiplier(0.5, inner)));
  EXPECT_EQ(scaled.type(), Type::SimmSpline);
  EXPECT_DOUBLE_EQ(scaled.scale(), 0.6);
  for (double x : {-2.5, -1.0, 0.3, 2.0}) {
    const FunctionValue a = plain.calc(x), b = scaled.calc(x);
    EXPECT_DOUBLE_EQ(b.value, 0.6 * a.value);
    EXPECT_DOUBLE_EQ(b.d1, 0.6 * a.d1);
    EXPECT_DOUBLE_EQ(b.d2, 0.6 * a.d2);
  }
}

TEST(FunctionEval, GcvSplineUsesSpecDegree) {
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) {
    x.push_back(0.2 * i);
    y.push_back(3 - 2 * x.back());
  }
  // A line is reproduced by every degree; degree 1 is piecewise linear so its d2 is 0.
  for (int degree : {1, 3, 5}) {
    const CompiledFunction f = compile(knots(Type::GCVSpline, x, y, degree));
    EXPECT_NEAR(f.calcValue(0.77), 3 - 1.54, 1e-12) << degree;
    EXPECT_NEAR(f.calcDerivative(1, 0.77), -2.0, 1e-10) << degree;
  }
  const CompiledFunction cubic =
      compile(knots(Type::GCVSpline, x, {0, 1, 0, 1, 0, 1, 0, 1, 0, 1}, 3));
  EXPECT_NEAR(cubic.calcDerivative(2, 0.0), 0.0, 1e-9);  // natural cubic: S'' = 0 at the ends
  const CompiledFunction quintic =
      compile(knots(Type::GCVSpline, x, {0, 1, 0, 1, 0, 1, 0, 1, 0, 1}, 5));
  EXPECT_GT(std::fabs(quintic.calcDerivative(2, 0.0)), 1.0);  // but a quintic's S'' is free
}

// Every function type: f' against differences of f, f'' against differences of f'.
TEST(FunctionEval, DerivativesMatchFiniteDifferences) {
  const std::vector<double> x{0, 0.3, 0.5, 1.1, 1.4, 2.0, 2.2};
  std::vector<double> y;
  for (double v : x) y.push_back(std::sin(2 * v) + 0.3 * v);
  FunctionSpec constant;
  constant.value = -0.4;
  const std::vector<std::pair<const char*, FunctionSpec>> cases{
      {"Constant", constant},
      {"Linear", coefficients(Type::Linear, {1.7, -0.2})},
      {"Polynomial", coefficients(Type::Polynomial, {0.5, -1, 2, 0.1, 3})},
      {"SimmSpline", knots(Type::SimmSpline, x, y)},
      {"SimmSpline knee", knots(Type::SimmSpline, kKneeX, kKneeY)},
      {"SimmSpline 3 knots", knots(Type::SimmSpline, {0, 1, 2.5}, {1, -1, 0.5})},
      {"NaturalCubicSpline", knots(Type::NaturalCubicSpline, x, y)},
      {"PiecewiseLinear", knots(Type::PiecewiseLinear, x, y)},
      {"GCVSpline 3", knots(Type::GCVSpline, x, y, 3)},
      {"GCVSpline 5", knots(Type::GCVSpline, x, y, 5)},
      {"Multiplier", multiplier(-2.0, knots(Type::SimmSpline, x, y))},
  };
  const double h = 1e-6;
  for (const auto& [name, spec] : cases) {
    const CompiledFunction f = compile(spec);
    // Points inside intervals (not on knots, where piecewise-linear f' jumps) and outside.
    for (double t : {-0.7, 0.13, 0.41, 0.8, 1.23, 1.77, 2.11, 2.9, -1.9, 1.0}) {
      const FunctionValue v = f.calc(t);
      EXPECT_EQ(v.value, f.calcValue(t)) << name;
      EXPECT_EQ(v.d1, f.calcDerivative(1, t)) << name;
      EXPECT_EQ(v.d2, f.calcDerivative(2, t)) << name;
      const double fd1 = test::centralDifference([&](double s) { return f.calcValue(s); }, t, h);
      const double fd2 =
          test::centralDifference([&](double s) { return f.calcDerivative(1, s); }, t, h);
      EXPECT_NEAR(v.d1, fd1, 1e-6 * std::max(1.0, std::fabs(v.d1))) << name << " at " << t;
      EXPECT_NEAR(v.d2, fd2, 1e-5 * std::max(1.0, std::fabs(v.d2))) << name << " at " << t;
    }
  }
}

TEST(FunctionEval, MalformedSpecs) {
  try {
    compile(coefficients(Type::Linear, {1, 2, 3}), "pelvis_tx");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "pelvis_tx (LinearFunction): expected 2 coefficients (slope, intercept), got 3");
  }
  try {
    compile(knots(Type::SimmSpline, {0, 1, 2}, {0, 1}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "SimmSpline: x has 3 values but y has 2");
  }
  try {
    compile(knots(Type::SimmSpline, {0, 1, 0.5}, {0, 1, 2}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "SimmSpline: knots must be increasing, but x[2] = 0.5 follows x[1] = 1");
  }
  try {
    compile(knots(Type::GCVSpline, {0, 1, 2, 3}, {0, 1, 2, 3}, 5));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "GCVSpline: a degree-5 spline needs at least 6 samples, got 4");
  }
  FunctionSpec empty;
  empty.type = Type::Multiplier;
  try {
    compile(empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "MultiplierFunction: expected exactly one inner function, got 0");
  }
  try {
    compile(coefficients(Type::Polynomial, {}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "PolynomialFunction: no coefficients");
  }
}

TEST(FunctionEval, TimeInterpolantRule) {
  EXPECT_EQ(timeInterpolantSpec({0.5}, {3.0}).type, Type::Constant);
  EXPECT_EQ(timeInterpolantSpec({0.5}, {3.0}).value, 3.0);
  EXPECT_EQ(timeInterpolantSpec({0, 1}, {1, 2}).type, Type::PiecewiseLinear);
  EXPECT_EQ(timeInterpolantSpec({0, 1, 2}, {1, 2, 0}).type, Type::PiecewiseLinear);
  const FunctionSpec four = timeInterpolantSpec({0, 1, 2, 3}, {1, 2, 0, 1});
  EXPECT_EQ(four.type, Type::GCVSpline);
  EXPECT_EQ(four.degree, 3);
  const CompiledFunction f = compile(four);
  EXPECT_NEAR(f.calcValue(2.0), 0.0, 1e-12);
  EXPECT_THROW(timeInterpolantSpec({}, {}), InputError);
  EXPECT_THROW(timeInterpolantSpec({0, 1}, {1}), InputError);
}

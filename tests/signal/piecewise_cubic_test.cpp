#include "signal/piecewise_cubic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

using namespace musco;

TEST(SimmSpline, TwoKnotsAreALine) {
  const PiecewiseCubic s = makeSimmSpline({1.0, 3.0}, {2.0, 6.0});
  for (double x : {-1.0, 1.0, 1.5, 2.9, 3.0, 5.0}) {
    EXPECT_NEAR(s.calcValue(x), 2.0 * x, 1e-15) << x;
    EXPECT_EQ(s.calcDerivative(1, x), 2.0) << x;
    EXPECT_EQ(s.calcDerivative(2, x), 0.0) << x;
  }
}

TEST(SimmSpline, ThreeKnotsAreTheParabola) {
  // Through (0, 1), (1, 2), (3, −2): p(x) = 1 + 2x − x², p' = 2 − 2x, p'' = −2.
  const PiecewiseCubic s = makeSimmSpline({0, 1, 3}, {1, 2, -2});
  for (double x : {0.0, 0.25, 1.0, 1.7, 2.5, 3.0}) {
    EXPECT_NEAR(s.calcValue(x), 1 + 2 * x - x * x, 1e-14) << x;
    EXPECT_NEAR(s.calcDerivative(1, x), 2 - 2 * x, 1e-14) << x;
    EXPECT_NEAR(s.calcDerivative(2, x), -2.0, 1e-14) << x;
    EXPECT_NEAR(s.calcDerivative(3, x), 0.0, 1e-14) << x;
  }
}

TEST(SimmSpline, FourOrMoreKnotsReproduceACubic) {
  // The divided-difference end conditions are exact for cubics, so the cubic is the spline.
  auto f = [](double x) { return 1 - x + 0.5 * x * x + 0.3 * x * x * x; };
  auto f1 = [](double x) { return -1 + x + 0.9 * x * x; };
  auto f2 = [](double x) { return 1 + 1.8 * x; };
  for (std::vector<double> x :
       {std::vector<double>{-1, 0.2, 0.5, 2}, {0, 0.1, 0.35, 0.4, 1, 1.2, 2.5}}) {
    std::vector<double> y;
    for (double v : x) y.push_back(f(v));
    const PiecewiseCubic s = makeSimmSpline(x, y);
    for (double t = x.front(); t <= x.back(); t += 0.0123) {
      EXPECT_NEAR(s.calcValue(t), f(t), 1e-13) << t;
      EXPECT_NEAR(s.calcDerivative(1, t), f1(t), 1e-12) << t;
      EXPECT_NEAR(s.calcDerivative(2, t), f2(t), 1e-11) << t;
      EXPECT_NEAR(s.calcDerivative(3, t), 1.8, 1e-10) << t;
    }
  }
}

TEST(SimmSpline, ExtrapolatesLinearlyWithEndSlopes) {
  auto f = [](double x) { return 1 - x + 0.5 * x * x + 0.3 * x * x * x; };
  const std::vector<double> x{0, 0.5, 1.0, 1.5, 2.0};
  std::vector<double> y;
  for (double v : x) y.push_back(f(v));
  const PiecewiseCubic s = makeSimmSpline(x, y);
  const double slope0 = -1.0, slope1 = -1 + 2.0 + 0.9 * 4.0;  // f'(0), f'(2)
  EXPECT_NEAR(s.calcValue(-0.5), f(0) - 0.5 * slope0, 1e-13);
  EXPECT_NEAR(s.calcValue(2.7), f(2) + 0.7 * slope1, 1e-12);
  EXPECT_NEAR(s.calcDerivative(1, -0.5), slope0, 1e-13);
  EXPECT_NEAR(s.calcDerivative(1, 2.7), slope1, 1e-12);
  EXPECT_EQ(s.calcDerivative(2, -0.5), 0.0);
  EXPECT_EQ(s.calcDerivative(2, 2.7), 0.0);
  EXPECT_EQ(s.calcDerivative(3, 2.7), 0.0);
}

TEST(SimmSpline, SnapsToEndKnots) {
  const PiecewiseCubic s = makeSimmSpline({0, 1, 2, 3}, {0.1, 0.7, 0.3, 0.9});
  EXPECT_EQ(s.calcValue(1e-13), 0.1);
  EXPECT_EQ(s.calcValue(3 - 1.5e-13), 0.9);
  EXPECT_NE(s.calcValue(1e-12), 0.1);
}

TEST(SimmSpline, RepeatedKnotsAreTolerated) {
  // OpenSim floors spacings at 1e-7 instead of failing.
  const PiecewiseCubic s = makeSimmSpline({0, 1, 1, 2}, {0, 1, 1, 0});
  EXPECT_TRUE(std::isfinite(s.calcValue(0.5)));
  EXPECT_TRUE(std::isfinite(s.calcValue(1.5)));
}

TEST(NaturalCubicSpline, ThreeKnotsByHand) {
  // Knots (0,0), (1,1), (2,0): σ_1 = −1/2, S'' (1) = −3; on [0,1] S = 1.5x − 0.5x³.
  const PiecewiseCubic s = makeNaturalCubicSpline({0, 1, 2}, {0, 1, 0});
  EXPECT_NEAR(s.calcValue(0.5), 0.6875, 1e-15);
  EXPECT_NEAR(s.calcValue(1.5), 0.6875, 1e-15);
  EXPECT_NEAR(s.calcDerivative(2, 1.0 - 1e-9), -3.0, 1e-8);
  EXPECT_NEAR(s.calcDerivative(1, 0.0), 1.5, 1e-15);
  EXPECT_NEAR(s.calcDerivative(1, 2.0), -1.5, 1e-15);
  EXPECT_NEAR(s.calcDerivative(2, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(s.calcDerivative(2, 2.0), 0.0, 1e-15);
}

TEST(NaturalCubicSpline, ZeroSecondDerivativeAtEndsAndInterpolates) {
  const std::vector<double> x{0, 0.3, 0.5, 1.1, 1.4, 2.0};
  std::vector<double> y;
  for (double v : x) y.push_back(std::sin(2 * v));
  const PiecewiseCubic s = makeNaturalCubicSpline(x, y);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s.calcValue(x[i]), y[i], 1e-15);
  EXPECT_NEAR(s.calcDerivative(2, 0.0), 0.0, 1e-14);
  EXPECT_NEAR(s.calcDerivative(2, 2.0), 0.0, 1e-14);
  // C²: second derivative continuous across an interior knot.
  EXPECT_NEAR(s.calcDerivative(2, 0.5 - 1e-10), s.calcDerivative(2, 0.5 + 1e-10), 1e-8);
}

TEST(PiecewiseLinear, SegmentsAndExtrapolation) {
  const PiecewiseCubic s = makePiecewiseLinear({0, 1, 3}, {0, 2, 1});
  EXPECT_NEAR(s.calcValue(0.5), 1.0, 1e-15);
  EXPECT_NEAR(s.calcValue(2.0), 1.5, 1e-15);
  EXPECT_EQ(s.calcDerivative(1, 0.5), 2.0);
  EXPECT_EQ(s.calcDerivative(1, 2.0), -0.5);
  EXPECT_EQ(s.calcDerivative(2, 2.0), 0.0);
  EXPECT_NEAR(s.calcValue(-1.0), -2.0, 1e-15);
  EXPECT_NEAR(s.calcValue(5.0), 0.0, 1e-15);
}

TEST(PiecewiseCubic, Errors) {
  try {
    makeSimmSpline({0, 2, 1}, {0, 1, 2}, "knee_r translation1");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "knee_r translation1: knots must be increasing, but x[2] = 1 follows x[1] = 2");
  }
  try {
    makeNaturalCubicSpline({0, 1, 2}, {0, 1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "NaturalCubicSpline: x has 3 values but y has 2");
  }
  try {
    makePiecewiseLinear({0}, {1});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "PiecewiseLinearFunction: needs at least 2 knots, got 1");
  }
}

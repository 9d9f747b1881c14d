#include "signal/spline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "finite_difference.hpp"
#include "signal/gcvspl.hpp"

using namespace musco;

namespace {

// Irregular knots on [0, 1.1].
std::vector<double> irregularKnots(int n) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = 0.1 * i + 0.02 * std::sin(1.7 * i) * (i > 0 && i < n - 1);
  return t;
}

std::vector<double> sample(const std::vector<double>& t, double (*f)(double)) {
  std::vector<double> y;
  for (double v : t) y.push_back(f(v));
  return y;
}

double line(double t) { return 0.7 - 1.3 * t; }
double quadratic(double t) { return 1 + 2 * t - 3 * t * t; }
double cubic(double t) { return 1 + 2 * t - 3 * t * t + 0.8 * t * t * t; }
double quintic(double t) { return 1 - t + 0.5 * std::pow(t, 3) + 2 * std::pow(t, 5); }

}  // namespace

// Bit identity needs OpenSim's own smoothing-parameter search (signal/gcvspl.hpp): the search
// stops at a data-dependent p (here 0 for some degrees, ~1e-20 for others), which the default
// GcvFit::Interpolate (p = 0) reproduces only to within rounding (next test, and
// spline_opensim_test.cpp on the sample tables).
TEST(GcvSpline, BitIdenticalToSplineFitter) {
  const std::vector<double> t = irregularKnots(15);
  const std::vector<double> y = sample(t, [](double v) { return std::sin(4 * v) + v; });
  for (int degree : {1, 3, 5, 7}) {
    const GcvSpline s(degree, t, y, "GCV spline", GcvFit::OpenSimSearch);
    for (double x : {0.0, 0.033, 0.5, 0.71, 1.17, t.back()})
      for (int order = 0; order <= 3; ++order)
        EXPECT_EQ(s.calcDerivative(order, x),
                  internal::splineFitterReference(degree, 15, t.data(), y.data(), order, x))
            << "degree " << degree << " order " << order << " t " << x;
  }
}

TEST(GcvSpline, InterpolateEqualsSplineFitterToRounding) {
  const std::vector<double> t = irregularKnots(15);
  const std::vector<double> y = sample(t, [](double v) { return std::sin(4 * v) + v; });
  for (int degree : {1, 3, 5, 7}) {
    const GcvSpline s(degree, t, y);
    double worst[4] = {0, 0, 0, 0};
    for (double x : {0.0, 0.033, 0.5, 0.71, 1.17, t.back()})
      for (int order = 0; order <= 3; ++order) {
        const double reference =
            internal::splineFitterReference(degree, 15, t.data(), y.data(), order, x);
        worst[order] = std::max(worst[order], std::fabs(s.calcDerivative(order, x) - reference) /
                                                  std::max(1.0, std::fabs(reference)));
      }
    std::printf(
        "degree %d: Interpolate vs SplineFitter, relative, orders 0-3: %.1e %.1e %.1e %.1e\n",
        degree, worst[0], worst[1], worst[2], worst[3]);
    // Knots 0.1 apart: rounding in the values grows by ~1/h per derivative order.
    for (int order = 0; order <= 3; ++order)
      EXPECT_LE(worst[order], 1e-14 * std::pow(10.0, order)) << degree << " " << order;
  }
}

TEST(GcvSpline, InterpolatesTheSamples) {
  const std::vector<double> t = irregularKnots(20);
  const std::vector<double> y = sample(t, [](double v) { return std::exp(v) * std::cos(3 * v); });
  for (int degree : {1, 3, 5, 7}) {
    const GcvSpline s(degree, t, y);
    double worst = 0;
    for (size_t i = 0; i < t.size(); ++i)
      worst = std::max(worst, std::fabs(s.calcValue(t[i]) - y[i]));
    std::printf("degree %d: worst error at the knots %.3e\n", degree, worst);
    EXPECT_LT(worst, 1e-12) << degree;
  }
}

// A natural spline of half-order m minimises ∫(S^(m))² among interpolants, so it reproduces
// exactly the polynomials of degree ≤ m − 1 (their m-th derivative vanishes). It does NOT
// reproduce a general polynomial of its own degree: the natural end conditions force
// S^(m) … S^(2m−2) to 0 at the ends (next test).
TEST(GcvSpline, ReproducesPolynomialsOfDegreeBelowHalfOrder) {
  const std::vector<double> t = irregularKnots(12);
  struct Case {
    int degree;
    double (*f)(double);
    double d1, d2;  // at x = 0.43
  } cases[] = {
      {3, line, -1.3, 0.0},
      {5, quadratic, 2 - 6 * 0.43, -6.0},
      {7, cubic, 2 - 6 * 0.43 + 2.4 * 0.43 * 0.43, -6 + 4.8 * 0.43},
  };
  for (const Case& c : cases) {
    const GcvSpline s(c.degree, t, sample(t, c.f));
    for (double x : {0.0, 0.043, 0.43, 0.999, t.back()}) {
      EXPECT_NEAR(s.calcValue(x), c.f(x), 1e-11) << c.degree << " at " << x;
    }
    EXPECT_NEAR(s.calcDerivative(1, 0.43), c.d1, 1e-9 * std::max(1.0, std::fabs(c.d1)));
    EXPECT_NEAR(s.calcDerivative(2, 0.43), c.d2, 1e-8 * std::max(1.0, std::fabs(c.d2)));
  }
}

TEST(GcvSpline, NaturalEndConditions) {
  const std::vector<double> t = irregularKnots(12);
  const GcvSpline quintic5(5, t, sample(t, quintic));
  // Derivatives m … 2m−2 = 3, 4 vanish at both ends; the quintic itself has 3rd derivative 3 at 0.
  for (double end : {t.front(), t.back()})
    for (int order : {3, 4}) {
      const double v = quintic5.calcDerivative(order, end + (end == 0 ? 1e-12 : -1e-12));
      std::printf("quintic spline: derivative %d at %.2f = %.3e\n", order, end, v);
      EXPECT_NEAR(v, 0.0, 1e-6) << order << " at " << end;
    }
  EXPECT_GT(std::fabs(quintic5.calcValue(0.05) - quintic(0.05)), 1e-7);  // not reproduced
  const GcvSpline cubic3(3, t, sample(t, cubic));
  EXPECT_NEAR(cubic3.calcDerivative(2, 1e-12), 0.0, 1e-6);
  EXPECT_NEAR(cubic3.calcDerivative(2, t.back() - 1e-12), 0.0, 1e-6);
}

// Interpolation error for a smooth function: O(h^{2m}) away from the ends, O(h^m) overall
// (the natural end conditions are wrong for sin). Halving h must reduce the interior error by at
// least 2^{2m−1} and the overall error by at least 2^{m−1}.
TEST(GcvSpline, ConvergesAtTheExpectedOrder) {
  auto f = [](double x) { return std::sin(2 * x); };
  for (int degree : {3, 5}) {
    const int m = (degree + 1) / 2;
    double previousInterior = 0, previousOverall = 0;
    for (int n : {21, 41, 81}) {
      std::vector<double> t(n), y(n);
      for (int i = 0; i < n; ++i) {
        t[i] = 2.0 * i / (n - 1);
        y[i] = f(t[i]);
      }
      const GcvSpline s(degree, t, y);
      double interior = 0, overall = 0;
      for (int k = 0; k <= 2000; ++k) {
        const double x = 2.0 * k / 2000;
        const double e = std::fabs(s.calcValue(x) - f(x));
        overall = std::max(overall, e);
        if (x > 0.6 && x < 1.4) interior = std::max(interior, e);
      }
      std::printf("degree %d, n = %d: interior error %.3e, overall %.3e\n", degree, n, interior,
                  overall);
      if (previousInterior > 0) {
        EXPECT_GT(previousInterior / interior, std::pow(2.0, 2 * m - 1)) << degree << " " << n;
        EXPECT_GT(previousOverall / overall, std::pow(2.0, m - 1)) << degree << " " << n;
      }
      previousInterior = interior;
      previousOverall = overall;
    }
  }
}

TEST(GcvSpline, DerivativesMatchFiniteDifferences) {
  const std::vector<double> t = irregularKnots(16);
  const std::vector<double> y = sample(t, [](double v) { return std::sin(5 * v) + v * v; });
  for (int degree : {3, 5, 7}) {
    const GcvSpline s(degree, t, y);
    for (double x : {0.04, 0.37, 0.62, 0.93, 1.31}) {
      for (int order = 1; order <= 3; ++order) {
        if (order == degree) continue;  // the top derivative is piecewise constant
        const double fd = test::centralDifference(
            [&](double v) { return s.calcDerivative(order - 1, v); }, x, 1e-6);
        const double exact = s.calcDerivative(order, x);
        EXPECT_NEAR(exact, fd, 1e-5 * std::max(1.0, std::fabs(exact)))
            << "degree " << degree << " order " << order << " at " << x;
      }
    }
  }
}

TEST(GcvSpline, ExtrapolatesWithPolynomialOfDegreeMMinusOne) {
  const std::vector<double> t = irregularKnots(12);
  const GcvSpline s(5, t, sample(t, [](double v) { return std::cos(3 * v); }));
  // Outside, S is the quadratic continuing the end: S''' = 0 and S'' equals its end value.
  for (double x : {-0.3, 1.6}) {
    EXPECT_EQ(s.calcDerivative(3, x), 0.0);
    const double end = x < 0 ? t.front() : t.back();
    EXPECT_NEAR(s.calcDerivative(2, x), s.calcDerivative(2, end), 1e-9);
    const double dx = x - end;
    const double taylor =
        s.calcValue(end) + dx * s.calcDerivative(1, end) + 0.5 * dx * dx * s.calcDerivative(2, end);
    EXPECT_NEAR(s.calcValue(x), taylor, 1e-9);
  }
}

TEST(SplineSet, MatchesOneSplinePerColumn) {
  const std::vector<double> t = irregularKnots(14);
  Eigen::MatrixXd data(14, 3);
  for (int i = 0; i < 14; ++i) {
    data(i, 0) = std::sin(t[i]);
    data(i, 1) = t[i] * t[i];
    data(i, 2) = std::exp(-t[i]);
  }
  // Both fits: Interpolate solves all columns with one factorisation, OpenSimSearch per column.
  for (GcvFit fit : {GcvFit::Interpolate, GcvFit::OpenSimSearch}) {
    const SplineSet set(5, t, data, "spline set", fit);
    ASSERT_EQ(set.numColumns(), 3);
    Eigen::VectorXd v(3), d1(3), d2(3);
    for (double x : {0.0, 0.21, 0.77, t.back(), 1.5}) {
      set.calc(x, v, d1, d2);
      for (int j = 0; j < 3; ++j) {
        const std::vector<double> column(data.col(j).data(), data.col(j).data() + 14);
        const GcvSpline one(5, t, column, "GCV spline", fit);
        EXPECT_EQ(v[j], one.calcValue(x)) << j << " " << x;
        EXPECT_EQ(d1[j], one.calcDerivative(1, x)) << j << " " << x;
        EXPECT_EQ(d2[j], one.calcDerivative(2, x)) << j << " " << x;
        EXPECT_EQ(set.calcDerivative(1, j, x), d1[j]);
      }
    }
  }
}

TEST(GcvSpline, InterpolatingDegree) {
  EXPECT_EQ(interpolatingDegree(5, 100), 5);
  EXPECT_EQ(interpolatingDegree(5, 6), 5);
  EXPECT_EQ(interpolatingDegree(5, 5), 3);
  EXPECT_EQ(interpolatingDegree(5, 4), 3);
  EXPECT_EQ(interpolatingDegree(5, 3), 1);
  EXPECT_EQ(interpolatingDegree(5, 2), 1);
  EXPECT_EQ(interpolatingDegree(3, 10), 3);
}

TEST(GcvSpline, Errors) {
  try {
    GcvSpline(5, {0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}, "knee_angle_r");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "knee_angle_r: a degree-5 spline needs at least 6 samples, got 5");
  }
  try {
    GcvSpline(3, {0, 1, 1, 3}, {0, 1, 2, 3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "GCV spline: times must be strictly increasing, but row 2 has 1 after 1");
  }
  try {
    GcvSpline(3, {0, 1, 2, 3}, {0, 1, 2});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "GCV spline: 4 times but 3 values");
  }
  try {
    SplineSet(3, {0, 1, 2, 3}, Eigen::MatrixXd::Zero(3, 2), "walk.mot");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "walk.mot: 4 times but 3 rows of data");
  }
}

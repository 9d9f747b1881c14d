// GridInterpolation: the control interpolants reproduce the polynomials each transcription
// implies, and the Hermite interpolant of lMT with vMT converges at its stated orders.
#include "verify/grid_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "common/error.hpp"

namespace musco::testing {
namespace {

std::vector<double> grid(Scheme scheme, int intervals, double t0 = 0.1, double t1 = 0.7) {
  TranscriptionOptions o;
  o.scheme = scheme;
  o.numIntervals = intervals;
  return gridTimes(o, t0, t1);
}

Eigen::VectorXd sampled(const std::vector<double>& t, double (*f)(double)) {
  Eigen::VectorXd v(t.size());
  for (size_t k = 0; k < t.size(); ++k) v[k] = f(t[k]);
  return v;
}

double quadratic(double t) { return 2 - 3 * t + 5 * t * t; }
double linear(double t) { return 2 - 3 * t; }

TEST(GridInterpolation, ControlsAreLinearForTrapezoidalAndQuadraticForHermiteSimpson) {
  const auto trap = grid(Scheme::Trapezoidal, 4), hs = grid(Scheme::HermiteSimpson, 4);
  const GridInterpolation it(trap, Scheme::Trapezoidal), ih(hs, Scheme::HermiteSimpson);
  const Eigen::VectorXd lt = sampled(trap, linear), qh = sampled(hs, quadratic);
  double worstLinear = 0, worstQuadratic = 0;
  for (double t = 0.1; t <= 0.7; t += 0.0137) {
    worstLinear = std::max(worstLinear, std::abs(it.interpolateControl(lt, t) - linear(t)));
    worstQuadratic =
        std::max(worstQuadratic, std::abs(ih.interpolateControl(qh, t) - quadratic(t)));
  }
  std::cout << "linear reproduced to " << worstLinear << ", quadratic to " << worstQuadratic
            << "\n";
  EXPECT_LT(worstLinear, 1e-13);
  EXPECT_LT(worstQuadratic, 1e-13);
  // A quadratic is not reproduced by the trapezoidal interpolant (a test that can fail).
  const Eigen::VectorXd qt = sampled(trap, quadratic);
  EXPECT_GT(std::abs(it.interpolateControl(qt, 0.175) - quadratic(0.175)), 1e-3);
  // Values at the grid points, midpoints included.
  for (size_t k = 0; k < hs.size(); ++k)
    EXPECT_NEAR(ih.interpolateControl(qh, hs[k]), qh[k], 1e-14);
}

double wave(double t) { return std::sin(3 * t) + 0.2 * std::cos(7 * t); }
double waveSlope(double t) { return 3 * std::cos(3 * t) - 1.4 * std::sin(7 * t); }

// max |y − p| and max |y' − p'| over a fine sampling of the window.
std::pair<double, double> hermiteErrors(Scheme scheme, int intervals) {
  const auto t = grid(scheme, intervals);
  const GridInterpolation g(t, scheme);
  const Eigen::VectorXd y = sampled(t, wave), v = sampled(t, waveSlope);
  double ev = 0, es = 0;
  for (int j = 0; j <= 2000; ++j) {
    const double s = 0.1 + 0.6 * j / 2000.0;
    const Eigen::Vector2d p = g.interpolateHermite(y, v, s);
    ev = std::max(ev, std::abs(p[0] - wave(s)));
    es = std::max(es, std::abs(p[1] - waveSlope(s)));
  }
  return {ev, es};
}

TEST(GridInterpolation, HermiteInterpolantConvergesAtItsOrder) {
  struct Case {
    Scheme scheme;
    double valueOrder, slopeOrder;
  };
  for (const Case c : {Case{Scheme::Trapezoidal, 4, 3}, Case{Scheme::HermiteSimpson, 6, 5}}) {
    const auto coarse = hermiteErrors(c.scheme, 8), fine = hermiteErrors(c.scheme, 16);
    const double pv = std::log2(coarse.first / fine.first),
                 ps = std::log2(coarse.second / fine.second);
    std::cout << toString(c.scheme) << ": value error " << coarse.first << " -> " << fine.first
              << " (order " << pv << "), slope error " << coarse.second << " -> " << fine.second
              << " (order " << ps << ")\n";
    EXPECT_NEAR(pv, c.valueOrder, 0.3);
    EXPECT_NEAR(ps, c.slopeOrder, 0.3);
  }
  // The stated bound h⁴/384·max|y⁽⁴⁾| holds for the cubic (max|y⁽⁴⁾| ≤ 81 + 0.2·2401).
  const double h = 0.6 / 8;
  EXPECT_LE(hermiteErrors(Scheme::Trapezoidal, 8).first, std::pow(h, 4) / 384 * (81 + 480.2));
}

TEST(GridInterpolation, RejectsGridsThatDoNotFitTheScheme) {
  EXPECT_THROW(GridInterpolation({0.0, 0.1, 0.2, 0.3}, Scheme::HermiteSimpson), Error);
  EXPECT_THROW(GridInterpolation({0.0, 0.06, 0.2}, Scheme::HermiteSimpson), Error);
  EXPECT_THROW(GridInterpolation({0.0, 0.2, 0.1}, Scheme::Trapezoidal), Error);
  EXPECT_NO_THROW(GridInterpolation({0.0, 0.1, 0.2}, Scheme::HermiteSimpson));
}

}  // namespace
}  // namespace musco::testing

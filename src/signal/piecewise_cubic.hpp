#pragma once
// Piecewise cubics in Forsythe–Malcolm–Moler form, as OpenSim's SimmSpline, NaturalCubicSpline
// and PiecewiseLinearFunction store them (../shared/docs/opensim-algorithms.md §0.1;
// Forsythe, Malcolm & Moler 1977, "Computer Methods for Mathematical Computations", SPLINE/SEVAL):
//
//   S(x) = y_k + δ(b_k + δ(c_k + δ d_k)),  δ = x − x_k,  x_k ≤ x ≤ x_{k+1} (binary search),
//   S(x) = y_0 + (x − x_0)·b_0 for x < x_0 and y_{n−1} + (x − x_{n−1})·b_{n−1} for x > x_{n−1}
//   (S' = the end slope and S'' = 0 outside), and S = y_0 (y_{n−1}) within 2e-13 of an end knot.
// Knot spacings h_i = max(1e-7, x_{i+1} − x_i), so repeated knots are tolerated as in OpenSim.
//
// Coefficient rules (n knots, n ≥ 2; n = 2 is always the straight line):
//  - SimmSpline: C² interpolant; n = 3 has S''' = 0 at both ends (the parabola); n ≥ 4 sets S'''
//    at each end to that of the cubic through the four end knots (divided differences), so it
//    reproduces cubics exactly.
//  - Natural cubic: C² interpolant with S'' = 0 at both ends.
//  - Piecewise linear: b_k = (y_{k+1} − y_k)/h_k, c = d = 0, b_{n−1} = b_{n−2}.
#include <string>
#include <vector>

namespace musco {

struct PiecewiseCubic {
  std::vector<double> x, y, b, c, d;  ///< all size n

  double calcValue(double t) const { return calcDerivative(0, t); }
  /// Derivative `order` (0 = value) at t; orders > 3 are 0. No allocation.
  double calcDerivative(int order, double t) const;
  /// Value and first two derivatives at t with a single search.
  void calc(double t, double& value, double& d1, double& d2) const;
};

/// Each checks n ≥ 2, equal sizes, finite values and non-decreasing x; throws musco::Error
/// naming `what` otherwise.
PiecewiseCubic makeSimmSpline(const std::vector<double>& x, const std::vector<double>& y,
                              const std::string& what = "SimmSpline");
PiecewiseCubic makeNaturalCubicSpline(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::string& what = "NaturalCubicSpline");
PiecewiseCubic makePiecewiseLinear(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::string& what = "PiecewiseLinearFunction");

}  // namespace musco

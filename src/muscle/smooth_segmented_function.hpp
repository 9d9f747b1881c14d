#pragma once
// A curve made of quintic Bézier segments with linear extrapolation: OpenSim's
// SmoothSegmentedFunction (../shared/docs/millard-curves.md §3; OpenSim 4.5.1
// Common/SmoothSegmentedFunction.cpp).
//
//   f(x) = y_min + k_min (x − x_min)             x < x_min
//        = y_i(u),  x_i(u) = x                   X₀⁽ⁱ⁾ ≤ x < X₅⁽ⁱ⁾ (the last segment also at x_max)
//        = y_max + k_max (x − x_max)             x > x_max
//   df/dx = y′/x′,  d²f/dx² = (y″/x′ − y′x″/x′²)/x′   (0 beyond first order when extrapolating)
//
// u solves x_i(u) = x to |x_i(u) − x| ≤ 100ε. OpenSim starts Newton from a spline guess; here the
// guess is a linear interpolation in a table of 17 samples of x_i(u), and Newton is safeguarded
// by bisection on the table bracket. The values do not depend on the guess (doc §3).
// NaN in gives NaN value and derivatives. Evaluation does not allocate.
#include <string>
#include <vector>

#include "muscle/quintic_bezier.hpp"

namespace musco {

/// f, df/dx and d²f/dx² at one x.
struct CurvePoint {
  double value = 0.0;
  double slope = 0.0;
  double curvature = 0.0;
};

class SmoothSegmentedFunction {
 public:
  /// The segments must be contiguous (X₅⁽ⁱ⁾ = X₀⁽ⁱ⁺¹⁾) with increasing x control values;
  /// the extrapolation passes through the first and last end points with slopes kMin and kMax.
  SmoothSegmentedFunction(std::string name, std::vector<QuinticBezierSegment> segments, double kMin,
                          double kMax);

  double calcValue(double x) const;
  /// d^order f / dx^order, order 0, 1 or 2 (musco::Error otherwise).
  double calcDerivative(double x, int order) const;
  CurvePoint calcValueAndDerivatives(double x) const;

  const std::string& getName() const { return name_; }
  const std::vector<QuinticBezierSegment>& getSegments() const { return segments_; }
  double getMinX() const { return xMin_; }
  double getMaxX() const { return xMax_; }
  double getMinY() const { return yMin_; }
  double getMaxY() const { return yMax_; }
  double getMinSlope() const { return kMin_; }
  double getMaxSlope() const { return kMax_; }

  /// The segment evaluated at x (half-open search; the last one is closed on the right), or −1
  /// when x is extrapolated or NaN.
  int findSegment(double x) const;
  /// u ∈ [0, 1] with x_i(u) = x to 100ε on segment i.
  double calcU(int segment, double x) const;

  static constexpr int kGuessSamples = 17;

 private:
  std::string name_;
  std::vector<QuinticBezierSegment> segments_;
  std::vector<std::array<double, kGuessSamples>> xSamples_;  ///< x_i(j/16)
  double xMin_, xMax_, yMin_, yMax_, kMin_, kMax_;
};

}  // namespace musco

#pragma once
// Interpolating natural splines, as OpenSim's GCVSpline / GCVSplineSet fit them
// (../shared/docs/opensim-algorithms.md §0.2; Woltring 1986, Adv. Eng. Software 8(2):104–113).
//
// For knots t_0 < … < t_{n−1} and half-order m = (d+1)/2 (clamped to 1..4, so d ∈ {1,3,5,7}),
// S is the natural spline of degree 2m−1 with S(t_i) = y_i that minimises ∫ (S^{(m)})² dt:
// piecewise polynomial of degree 2m−1, C^{2m−2}, with S^{(j)}(t_0) = S^{(j)}(t_{n−1}) = 0 for
// j = m … 2m−2, and a polynomial of degree m−1 outside [t_0, t_{n−1}]. It is the spline of
// SimTK::SplineFitter<Real>::fitFromErrorVariance(d, t, y, 0.0), computed by the same GCVSPL code:
// by default with the smoothing parameter fixed at 0 (GcvFit::Interpolate: equal to OpenSim's
// to within rounding, ~100× faster), or by OpenSim's own search (GcvFit::OpenSimSearch: bit for
// bit). See signal/gcvspl.hpp. Needs n ≥ 2m.
//
// Consequences worth knowing: S reproduces polynomials of degree ≤ m−1 exactly (a quintic spline
// reproduces quadratics, not quintics); for smooth data the error is O(h^{2m}) in the interior
// but only O(h^m) near the ends, where the natural end conditions are wrong for general data.
//
// Units: those of t and y; derivative k has units of y / t^k. Sizes: t and every column n.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace musco {

/// Largest odd degree ≤ min(requested, n−1), at least 1: the degree a GCV spline through n
/// samples can have (opensim-formats.md §4, "degree min(5, N−1)").
int interpolatingDegree(int requested, int n);

/// How GCVSPL is called (signal/gcvspl.hpp). The two agree to within rounding: on the sample
/// tables values differ by ≤ 1.2e-15 of the column's largest value, derivatives by no more than
/// moving every sample by one ulp changes them (tests/signal/spline_opensim_test.cpp prints them).
enum class GcvFit {
  Interpolate,    ///< smoothing parameter 0, one band factorisation shared by all columns
  OpenSimSearch,  ///< SplineFitter's variance-0 search per column: bit-identical to OpenSim
};

/// One interpolating GCV spline y(t).
class GcvSpline {
 public:
  GcvSpline() = default;
  /// Throws InputError if t, y sizes differ, n < d+1 (after clamping m), t is not strictly
  /// increasing or a value is not finite. `what` names the data in messages.
  GcvSpline(int degree, std::vector<double> t, const std::vector<double>& y,
            const std::string& what = "GCV spline", GcvFit fit = GcvFit::Interpolate);

  int degree() const { return 2 * halfOrder_ - 1; }
  int numKnots() const { return static_cast<int>(t_.size()); }
  const std::vector<double>& knots() const { return t_; }

  double calcValue(double t) const { return calcDerivative(0, t); }
  /// order 0 = value; any order ≥ 0 (orders ≥ 2m give 0). No allocation.
  double calcDerivative(int order, double t) const;

 private:
  int halfOrder_ = 0;
  std::vector<double> t_, c_;
};

/// One GCV spline per column of `data` (rows = samples) over the same knots, evaluated together.
class SplineSet {
 public:
  SplineSet() = default;
  /// Same checks as GcvSpline; `what` names the data in messages.
  SplineSet(int degree, std::vector<double> t, const Eigen::MatrixXd& data,
            const std::string& what = "spline set", GcvFit fit = GcvFit::Interpolate);

  int degree() const { return 2 * halfOrder_ - 1; }
  int numColumns() const { return numColumns_; }
  int numKnots() const { return static_cast<int>(t_.size()); }
  const std::vector<double>& knots() const { return t_; }

  double calcDerivative(int order, int column, double t) const;
  /// Derivative `order` of every column at t into out (size numColumns). No allocation.
  void calcDerivatives(int order, double t, Eigen::Ref<Eigen::VectorXd> out) const;
  /// Value, first and second derivative of every column at t (each size numColumns).
  void calc(double t, Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::VectorXd> d1,
            Eigen::Ref<Eigen::VectorXd> d2) const;

 private:
  int halfOrder_ = 0;
  int numColumns_ = 0;
  std::vector<double> t_;
  std::vector<double> c_;  ///< row-major n × numColumns: knot i, column j at i·numColumns + j
};

}  // namespace musco

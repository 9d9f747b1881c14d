#pragma once
// Thin, Simbody-free entry points to Woltring's GCVSPL as shipped in SimTKmath (the code OpenSim's
// GCVSpline and SimTK::SplineFitter call). Internal to signal/: use GcvSpline / SplineSet.
//
// Fit: the natural spline of degree 2m−1 (half-order m) through (x_i, y_i), i = 0..n−1, all
// weights 1, smoothing chosen from the error variance (mode 3) with variance 0, i.e. exactly the
// call SimTK::SplineFitter<Real>::fitFromErrorVariance(2m−1, x, y, 0.0) makes. Output: n
// coefficients of GCVSPL's representation (not values), written with stride `stride`.
// Evaluate: the derivative of order `order` (0 = value) at t by GCVSPL's SPLDER; outside
// [x_0, x_{n−1}] it is the natural extension (a polynomial of degree m−1), as in OpenSim, whose
// release builds do not run Simbody's range assertion.
// Source: Woltring, H.J. (1986) Adv. Eng. Software 8(2):104–113; simmath/internal/GCVSPLUtil.h.

namespace musco::internal {

/// Returns GCVSPL's error code (0 ok, 1 too few points / bad m, 2 x not strictly increasing).
int gcvsplFit(int halfOrder, int n, const double* x, const double* y, double* coefficients,
              int stride);

/// `interval` is SPLDER's search hint (in/out); any value is valid, the result does not depend
/// on it. `work` must hold 2·halfOrder doubles.
double gcvsplEval(int order, int halfOrder, int n, double t, const double* x,
                  const double* coefficients, int stride, int& interval, double* work);

/// The literal OpenSim path, for tests only: SimTK::SplineFitter<Real>::fitFromErrorVariance
/// (degree, x, y, 0.0).getSpline() evaluated with calcValue/calcDerivative (t inside the knots).
double splineFitterReference(int degree, int n, const double* x, const double* y, int order,
                             double t);

}  // namespace musco::internal

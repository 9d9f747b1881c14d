#pragma once
// Thin, Simbody-free entry points to Woltring's GCVSPL as shipped in SimTKmath (the code OpenSim's
// GCVSpline and SimTK::SplineFitter call). Internal to signal/: use GcvSpline / SplineSet.
//
// The spline: the natural spline of degree 2m−1 (half-order m) through (x_i, y_i), i = 0..n−1,
// all weights 1. GCVSPL solves (B + p·E) c = y, band matrices of half-bandwidth m that depend on
// x only; c are the n coefficients of GCVSPL's representation (not values). The interpolant is
// p = 0.
// - gcvsplFit: exactly the call SimTK::SplineFitter<Real>::fitFromErrorVariance(2m−1, x, y, 0.0)
//   makes: mode 3 (known error variance) with variance 0, in which GCVSPL searches p, factorising
//   B + p·E and computing the trace of its inverse at every trial p. The p it stops at depends
//   on the data (0, or 1e-27…1e-22 on the sample tables, 2e-11 on a constant column: where
//   rounding stops the residual from decreasing), so only this call reproduces SplineFitter bit
//   for bit.
// - gcvsplInterpolate: mode 1 (prescribed p) with p = 0, all columns in one call: one
//   factorisation of B, one back-substitution per column. About 100× faster; the result differs
//   from gcvsplFit by the effect of its stopping p, which is below rounding (as small as the
//   change caused by moving every y_i by one ulp; tests/signal/spline_opensim_test.cpp).
// Evaluate: the derivative of order `order` (0 = value) at t by GCVSPL's SPLDER; outside
// [x_0, x_{n−1}] it is the natural extension (a polynomial of degree m−1), as in OpenSim, whose
// release builds do not run Simbody's range assertion.
// Source: Woltring, H.J. (1986) Adv. Eng. Software 8(2):104–113; simmath/internal/GCVSPLUtil.h.

namespace musco::internal {

/// Returns GCVSPL's error code (0 ok, 1 too few points / bad m, 2 x not strictly increasing).
int gcvsplFit(int halfOrder, int n, const double* x, const double* y, double* coefficients,
              int stride);

/// `numColumns` data columns over the same x: column j is y[j·n … j·n + n−1] (column-major).
/// Coefficient i of column j is written to coefficients[i·stride + j]. Same error codes.
int gcvsplInterpolate(int halfOrder, int n, const double* x, int numColumns, const double* y,
                      double* coefficients, int stride);

/// `interval` is SPLDER's search hint (in/out); any value is valid, the result does not depend
/// on it. `work` must hold 2·halfOrder doubles.
double gcvsplEval(int order, int halfOrder, int n, double t, const double* x,
                  const double* coefficients, int stride, int& interval, double* work);

/// The literal OpenSim path, for tests only: SimTK::SplineFitter<Real>::fitFromErrorVariance
/// (degree, x, y, 0.0).getSpline() evaluated with calcValue/calcDerivative (t inside the knots).
double splineFitterReference(int degree, int n, const double* x, const double* y, int order,
                             double t);
/// The same at numT points t, orders 0..maxOrder, from one fit: out[order·numT + k].
void splineFitterReference(int degree, int n, const double* x, const double* y, int numT,
                           const double* t, int maxOrder, double* out);

}  // namespace musco::internal

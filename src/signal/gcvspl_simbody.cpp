// The only translation unit of signal/ that includes Simbody (see gcvspl.hpp).
#include <simmath/internal/GCVSPLUtil.h>
#include <simmath/internal/SplineFitter.h>

#include <vector>

#include "signal/gcvspl.hpp"

namespace musco::internal {

int gcvsplFit(int halfOrder, int n, const double* x, const double* y, double* coefficients,
              int stride) {
  // Same arguments as GCVSPLUtil::gcvspl<1> builds for SplineFitter::fitFromErrorVariance.
  std::vector<double> yv(y, y + n), wx(n, 1.0), c(n), wk(6 * (halfOrder * n + 1) + n);
  double wy = 1.0, val = 0.0;
  int ny = n, m = halfOrder, nn = n, k = 1, md = 3, nc = n, ier = 0;
  SimTK_gcvspl_(x, yv.data(), &ny, wx.data(), &wy, &m, &nn, &k, &md, &val, c.data(), &nc, wk.data(),
                &ier);
  if (ier == 0)
    for (int i = 0; i < n; ++i) coefficients[i * stride] = c[i];
  return ier;
}

int gcvsplInterpolate(int halfOrder, int n, const double* x, int numColumns, const double* y,
                      double* coefficients, int stride) {
  // Mode 1 with p = val = 0; wk as GCVSPLUtil sizes it (it does not depend on K).
  std::vector<double> wx(n, 1.0), wy(numColumns, 1.0), c(static_cast<size_t>(n) * numColumns),
      wk(6 * (halfOrder * n + 1) + n);
  double val = 0.0;
  int ny = n, m = halfOrder, nn = n, k = numColumns, md = 1, nc = n, ier = 0;
  SimTK_gcvspl_(x, y, &ny, wx.data(), wy.data(), &m, &nn, &k, &md, &val, c.data(), &nc, wk.data(),
                &ier);
  if (ier == 0)
    for (int j = 0; j < numColumns; ++j)
      for (int i = 0; i < n; ++i) coefficients[i * stride + j] = c[static_cast<size_t>(j) * n + i];
  return ier;
}

double gcvsplEval(int order, int halfOrder, int n, double t, const double* x,
                  const double* coefficients, int stride, int& interval, double* work) {
  int ider = order, m = halfOrder, nn = n;
  return SimTK_splder_(&ider, &m, &nn, &t, x, coefficients, &interval, work, stride);
}

namespace {

SimTK::Spline splineFitterSpline(int degree, int n, const double* x, const double* y) {
  SimTK::Vector xv(n), yv(n);
  for (int i = 0; i < n; ++i) {
    xv[i] = x[i];
    yv[i] = y[i];
  }
  return SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(degree, xv, yv, 0.0).getSpline();
}

double evaluate(const SimTK::Spline& spline, int order, double t) {
  return order == 0 ? spline.calcValue(t) : spline.calcDerivative(order, t);
}

}  // namespace

double splineFitterReference(int degree, int n, const double* x, const double* y, int order,
                             double t) {
  return evaluate(splineFitterSpline(degree, n, x, y), order, t);
}

void splineFitterReference(int degree, int n, const double* x, const double* y, int numT,
                           const double* t, int maxOrder, double* out) {
  const SimTK::Spline spline = splineFitterSpline(degree, n, x, y);
  for (int order = 0; order <= maxOrder; ++order)
    for (int k = 0; k < numT; ++k) out[order * numT + k] = evaluate(spline, order, t[k]);
}

}  // namespace musco::internal

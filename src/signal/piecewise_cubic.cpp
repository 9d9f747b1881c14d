#include "signal/piecewise_cubic.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

constexpr double kTinySpacing = 1e-7;  // OpenSim's TINY_NUMBER
constexpr double kEndSnap = 2e-13;     // OpenSim's ROUNDOFF_ERROR

double spacing(const std::vector<double>& x, int i) {
  return std::max(kTinySpacing, x[i + 1] - x[i]);
}

PiecewiseCubic checkedKnots(const std::vector<double>& x, const std::vector<double>& y,
                            const std::string& what) {
  if (x.size() != y.size())
    throw Error(fmt::format("{}: x has {} values but y has {}", what, x.size(), y.size()));
  if (x.size() < 2) throw Error(fmt::format("{}: needs at least 2 knots, got {}", what, x.size()));
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw Error(fmt::format("{}: knot {} is not finite", what, i));
    if (i > 0 && x[i] < x[i - 1])
      throw Error(fmt::format("{}: knots must be increasing, but x[{}] = {} follows x[{}] = {}",
                              what, i, x[i], i - 1, x[i - 1]));
  }
  const size_t n = x.size();
  return PiecewiseCubic{x, y, std::vector<double>(n), std::vector<double>(n),
                        std::vector<double>(n)};
}

// The straight line through two knots (every rule's n = 2 case).
void setLine(PiecewiseCubic& s) {
  const double slope = (s.y[1] - s.y[0]) / spacing(s.x, 0);
  s.b[0] = s.b[1] = slope;
  s.c[0] = s.c[1] = s.d[0] = s.d[1] = 0.0;
}

// With c = σ (S''(x_i) = 6σ_i) and d = h, computes b, c, d as FMM SPLINE does.
void finishCoefficients(PiecewiseCubic& s) {
  const int n = static_cast<int>(s.x.size());
  const int nm1 = n - 1, nm2 = n - 2;
  auto& b = s.b;
  auto& c = s.c;
  auto& d = s.d;
  b[nm1] = (s.y[nm1] - s.y[nm2]) / d[nm2] + d[nm2] * (c[nm2] + 2.0 * c[nm1]);
  for (int i = 0; i < nm1; ++i) {
    b[i] = (s.y[i + 1] - s.y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
    d[i] = (c[i + 1] - c[i]) / d[i];
    c[i] *= 3.0;
  }
  c[nm1] *= 3.0;
  d[nm1] = d[nm2];
}

// Rows first..last of the symmetric tridiagonal system (diagonal b, off-diagonal d, right side
// c): forward elimination and back substitution as in FMM SPLINE; c becomes σ.
void solveTridiagonal(PiecewiseCubic& s, int first, int last) {
  for (int i = first + 1; i <= last; ++i) {
    const double t = s.d[i - 1] / s.b[i - 1];
    s.b[i] -= t * s.d[i - 1];
    s.c[i] -= t * s.c[i - 1];
  }
  s.c[last] /= s.b[last];
  for (int i = last - 1; i >= first; --i) s.c[i] = (s.c[i] - s.d[i] * s.c[i + 1]) / s.b[i];
}

// Tridiagonal system of FMM SPLINE for the interior rows.
void setInteriorRows(PiecewiseCubic& s) {
  const int n = static_cast<int>(s.x.size());
  s.d[0] = spacing(s.x, 0);
  s.c[1] = (s.y[1] - s.y[0]) / s.d[0];
  for (int i = 1; i < n - 1; ++i) {
    s.d[i] = spacing(s.x, i);
    s.b[i] = 2.0 * (s.d[i - 1] + s.d[i]);
    s.c[i + 1] = (s.y[i + 1] - s.y[i]) / s.d[i];
    s.c[i] = s.c[i + 1] - s.c[i];
  }
}

// Index k with x_k ≤ t ≤ x_{k+1}, for x_0 < t < x_{n−1} (OpenSim's binary search).
int findInterval(const std::vector<double>& x, double t) {
  const int n = static_cast<int>(x.size());
  if (n < 3) return 0;
  int i = 0, j = n;
  while (true) {
    const int k = (i + j) / 2;
    if (t < x[k])
      j = k;
    else if (t > x[k + 1])
      i = k;
    else
      return k;
  }
}

}  // namespace

PiecewiseCubic makeSimmSpline(const std::vector<double>& x, const std::vector<double>& y,
                              const std::string& what) {
  PiecewiseCubic s = checkedKnots(x, y, what);
  const int n = static_cast<int>(x.size());
  if (n == 2) {
    setLine(s);
    return s;
  }
  const int nm1 = n - 1, nm2 = n - 2;
  setInteriorRows(s);
  // End conditions: S''' at each end from divided differences (zero when n = 3).
  s.b[0] = -s.d[0];
  s.b[nm1] = -s.d[nm2];
  s.c[0] = s.c[nm1] = 0.0;
  if (n > 3) {
    auto gap = [&](int hi, int lo) { return std::max(kTinySpacing, x[hi] - x[lo]); };
    s.c[0] = s.c[2] / gap(3, 1) - s.c[1] / gap(2, 0);
    s.c[nm1] = s.c[nm2] / gap(nm1, n - 3) - s.c[n - 3] / gap(nm2, n - 4);
    s.c[0] = s.c[0] * s.d[0] * s.d[0] / gap(3, 0);
    s.c[nm1] = -s.c[nm1] * s.d[nm2] * s.d[nm2] / gap(nm1, n - 4);
  }
  solveTridiagonal(s, 0, nm1);
  finishCoefficients(s);
  return s;
}

PiecewiseCubic makeNaturalCubicSpline(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::string& what) {
  PiecewiseCubic s = checkedKnots(x, y, what);
  const int n = static_cast<int>(x.size());
  if (n == 2) {
    setLine(s);
    return s;
  }
  setInteriorRows(s);
  // σ_0 = σ_{n−1} = 0 (S'' = 6σ vanishes at the ends). Interior rows i = 1..n−2:
  // h_{i−1}σ_{i−1} + 2(h_{i−1} + h_i)σ_i + h_iσ_{i+1} = Δ_i − Δ_{i−1}, solved by Thomas'
  // algorithm with the same elimination order as FMM.
  solveTridiagonal(s, 1, n - 2);
  s.c[0] = s.c[n - 1] = 0.0;
  finishCoefficients(s);
  return s;
}

PiecewiseCubic makePiecewiseLinear(const std::vector<double>& x, const std::vector<double>& y,
                                   const std::string& what) {
  PiecewiseCubic s = checkedKnots(x, y, what);
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n - 1; ++i) s.b[i] = (y[i + 1] - y[i]) / spacing(x, i);
  s.b[n - 1] = s.b[n - 2];
  return s;
}

double PiecewiseCubic::calcDerivative(int order, double t) const {
  const int n = static_cast<int>(x.size());
  if (order > 3) return 0.0;
  if (t < x[0] || t > x[n - 1]) {
    const bool left = t < x[0];
    const double slope = left ? b[0] : b[n - 1];
    if (order == 0) return left ? y[0] + (t - x[0]) * slope : y[n - 1] + (t - x[n - 1]) * slope;
    return order == 1 ? slope : 0.0;
  }
  const bool atFirst = std::fabs(t - x[0]) <= kEndSnap;
  if (atFirst || std::fabs(t - x[n - 1]) <= kEndSnap) {
    const int e = atFirst ? 0 : n - 1;
    switch (order) {
      case 0:
        return y[e];
      case 1:
        return b[e];
      case 2:
        return 2.0 * c[e];
      default:
        return 6.0 * d[e];
    }
  }
  const int k = findInterval(x, t);
  const double dx = t - x[k];
  switch (order) {
    case 0:
      return y[k] + dx * (b[k] + dx * (c[k] + dx * d[k]));
    case 1:
      return b[k] + dx * (2.0 * c[k] + 3.0 * dx * d[k]);
    case 2:
      return 2.0 * c[k] + 6.0 * dx * d[k];
    default:
      return 6.0 * d[k];
  }
}

void PiecewiseCubic::calc(double t, double& value, double& d1, double& d2) const {
  const int n = static_cast<int>(x.size());
  if (t < x[0] || t > x[n - 1] || std::fabs(t - x[0]) <= kEndSnap ||
      std::fabs(t - x[n - 1]) <= kEndSnap) {
    value = calcDerivative(0, t);
    d1 = calcDerivative(1, t);
    d2 = calcDerivative(2, t);
    return;
  }
  const int k = findInterval(x, t);
  const double dx = t - x[k];
  value = y[k] + dx * (b[k] + dx * (c[k] + dx * d[k]));
  d1 = b[k] + dx * (2.0 * c[k] + 3.0 * dx * d[k]);
  d2 = 2.0 * c[k] + 6.0 * dx * d[k];
}

}  // namespace musco

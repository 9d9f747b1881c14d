#pragma once
// Forward-mode dual numbers for exact directional derivatives of the path geometry
// (path_geometry.hpp, wrap_*.hpp): x = v + Σ_k d_k ε_k with ε_j ε_k = 0, so for smooth f
//   f(x) = f(v) + f'(v) Σ_k d_k ε_k,
// i.e. one evaluation in Dual<N> gives f and its derivatives along N directions at once.
// Comparisons look at the value part only, so branches and iteration counts are those of the
// double evaluation at the same point and the derivative is that of the very function it
// computes (piecewise: undefined exactly on a switch). Works as an Eigen scalar; mixed
// double–Dual arithmetic is supported for scalars (Eigen matrices are cast to Dual first).
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace musco {

template <int N>
struct Dual {
  double v = 0.0;
  std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: implicit, constants enter as Dual
  Dual(double value, const std::array<double, N>& der) : v(value), d(der) {}

  Dual& operator+=(const Dual& b) { return *this = *this + b; }
  Dual& operator-=(const Dual& b) { return *this = *this - b; }
  Dual& operator*=(const Dual& b) { return *this = *this * b; }
  Dual& operator/=(const Dual& b) { return *this = *this / b; }

  // f(x) = f(v) + f'(v) d: the chain rule for one scalar function.
  Dual chain(double fv, double dfdv) const {
    Dual r(fv);
    for (int k = 0; k < N; ++k) r.d[k] = dfdv * d[k];
    return r;
  }

  friend Dual operator-(const Dual& a) { return a.chain(-a.v, -1.0); }
  friend Dual operator+(const Dual& a, const Dual& b) {
    Dual r(a.v + b.v);
    for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
    return r;
  }
  friend Dual operator-(const Dual& a, const Dual& b) {
    Dual r(a.v - b.v);
    for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
    return r;
  }
  friend Dual operator*(const Dual& a, const Dual& b) {
    Dual r(a.v * b.v);
    for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
    return r;
  }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const double q = a.v / b.v;
    Dual r(q);
    for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] - q * b.d[k]) / b.v;
    return r;
  }
  friend Dual operator+(const Dual& a, double b) { return Dual(a.v + b, a.d); }
  friend Dual operator+(double a, const Dual& b) { return Dual(a + b.v, b.d); }
  friend Dual operator-(const Dual& a, double b) { return Dual(a.v - b, a.d); }
  friend Dual operator-(double a, const Dual& b) { return b.chain(a - b.v, -1.0); }
  friend Dual operator*(const Dual& a, double b) { return a.chain(a.v * b, b); }
  friend Dual operator*(double a, const Dual& b) { return b.chain(a * b.v, a); }
  friend Dual operator/(const Dual& a, double b) { return a.chain(a.v / b, 1.0 / b); }
  friend Dual operator/(double a, const Dual& b) {
    const double q = a / b.v;
    return b.chain(q, -q / b.v);
  }

  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }
  friend bool operator<(const Dual& a, double b) { return a.v < b; }
  friend bool operator>(const Dual& a, double b) { return a.v > b; }
  friend bool operator<=(const Dual& a, double b) { return a.v <= b; }
  friend bool operator>=(const Dual& a, double b) { return a.v >= b; }
  friend bool operator==(const Dual& a, double b) { return a.v == b; }
  friend bool operator!=(const Dual& a, double b) { return a.v != b; }
  friend bool operator<(double a, const Dual& b) { return a < b.v; }
  friend bool operator>(double a, const Dual& b) { return a > b.v; }
  friend bool operator<=(double a, const Dual& b) { return a <= b.v; }
  friend bool operator>=(double a, const Dual& b) { return a >= b.v; }

  // Elementary functions (found by argument-dependent lookup, as Eigen's numext does).
  friend Dual sqrt(const Dual& a) {
    const double s = std::sqrt(a.v);
    return a.chain(s, 0.5 / s);
  }
  friend Dual abs(const Dual& a) { return a.chain(std::abs(a.v), a.v >= 0.0 ? 1.0 : -1.0); }
  friend Dual sin(const Dual& a) { return a.chain(std::sin(a.v), std::cos(a.v)); }
  friend Dual cos(const Dual& a) { return a.chain(std::cos(a.v), -std::sin(a.v)); }
  friend Dual acos(const Dual& a) {
    return a.chain(std::acos(a.v), -1.0 / std::sqrt(1 - a.v * a.v));
  }
  friend Dual asin(const Dual& a) {
    return a.chain(std::asin(a.v), 1.0 / std::sqrt(1 - a.v * a.v));
  }
  friend Dual pow(const Dual& a, double p) {
    return a.chain(std::pow(a.v, p), p * std::pow(a.v, p - 1.0));
  }
  friend Dual atan2(const Dual& y, const Dual& x) {
    const double r2 = x.v * x.v + y.v * y.v;
    Dual r(std::atan2(y.v, x.v));
    for (int k = 0; k < N; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) / r2;
    return r;
  }
  friend Dual hypot(const Dual& x, const Dual& y) {
    const double h = std::hypot(x.v, y.v);
    Dual r(h);
    for (int k = 0; k < N; ++k) r.d[k] = (x.v * x.d[k] + y.v * y.d[k]) / h;
    return r;
  }
  friend bool isnan(const Dual& a) { return std::isnan(a.v); }
};

/// The value part (the identity on double).
inline double value(double x) { return x; }
template <int N>
double value(const Dual<N>& x) {
  return x.v;
}

/// The lanes of the path geometry's dual evaluations (coordinates per evaluation).
constexpr int kDualLanes = 4;
using DualL = Dual<kDualLanes>;

}  // namespace musco

namespace Eigen {

template <int N>
struct NumTraits<musco::Dual<N>> : NumTraits<double> {
  using Real = musco::Dual<N>;
  using NonInteger = musco::Dual<N>;
  using Nested = musco::Dual<N>;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N,
    AddCost = 1 + N,
    MulCost = 1 + 2 * N
  };
};

template <int N, typename Op>
struct ScalarBinaryOpTraits<musco::Dual<N>, double, Op> {
  using ReturnType = musco::Dual<N>;
};
template <int N, typename Op>
struct ScalarBinaryOpTraits<double, musco::Dual<N>, Op> {
  using ReturnType = musco::Dual<N>;
};

}  // namespace Eigen

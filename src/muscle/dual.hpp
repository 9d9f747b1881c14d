#pragma once
// Dual2<N>: a forward-mode second-order ("hyper-dual") number in N independent variables.
//
// A Dual2 carries the truncated Taylor expansion of a scalar function u(x), x ∈ ℝ^N:
//   v = u(x),  g_i = ∂u/∂x_i,  h_ij = ∂²u/∂x_i∂x_j   (h symmetric, stored dense row-major).
// Arithmetic propagates all three exactly (no truncation error, no finite differences):
//   (u·w)  : g = u·g_w + w·g_u,  H = u·H_w + w·H_u + g_u g_wᵀ + g_w g_uᵀ
//   φ(u)   : g = φ'(u)·g_u,      H = φ'(u)·H_u + φ''(u)·g_u g_uᵀ
// Everything lives on the stack (sizeof = (1 + N + N²) doubles): no allocation, so templated
// scalar code instantiated with Dual2<N> gives exact gradients and Hessians cheaply for small N.
// Reference: the chain rule; cf. Fike & Alonso (2011), "The development of hyper-dual numbers
// for exact second-derivative calculations", AIAA 2011-886.
#include <array>
#include <cmath>

namespace musco {

template <int N>
struct Dual2 {
  double v = 0.0;
  std::array<double, N> g{};
  std::array<double, N * N> h{};

  Dual2() = default;
  /// A constant (zero derivatives). Implicit so that generic code can write `T x = 1.0;`.
  Dual2(double value) : v(value) {}  // NOLINT(google-explicit-constructor)

  /// The independent variable number i (0-based) with value `value`.
  static Dual2 variable(double value, int i) {
    Dual2 d(value);
    d.g[i] = 1.0;
    return d;
  }
  double hess(int i, int j) const { return h[i * N + j]; }
};

/// Value of a double or of a Dual2 (generic code uses it for branches and tolerances).
inline double valueOf(double x) { return x; }
template <int N>
double valueOf(const Dual2<N>& x) {
  return x.v;
}

/// φ(u) from φ(u.v), φ'(u.v), φ''(u.v).
template <int N>
Dual2<N> chain(const Dual2<N>& u, double f0, double f1, double f2) {
  Dual2<N> r(f0);
  for (int i = 0; i < N; ++i) r.g[i] = f1 * u.g[i];
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) r.h[i * N + j] = f1 * u.h[i * N + j] + f2 * u.g[i] * u.g[j];
  return r;
}

template <int N>
Dual2<N> operator-(const Dual2<N>& u) {
  Dual2<N> r(-u.v);
  for (int i = 0; i < N; ++i) r.g[i] = -u.g[i];
  for (int k = 0; k < N * N; ++k) r.h[k] = -u.h[k];
  return r;
}

template <int N>
Dual2<N> operator+(const Dual2<N>& u, const Dual2<N>& w) {
  Dual2<N> r(u.v + w.v);
  for (int i = 0; i < N; ++i) r.g[i] = u.g[i] + w.g[i];
  for (int k = 0; k < N * N; ++k) r.h[k] = u.h[k] + w.h[k];
  return r;
}
template <int N>
Dual2<N> operator-(const Dual2<N>& u, const Dual2<N>& w) {
  Dual2<N> r(u.v - w.v);
  for (int i = 0; i < N; ++i) r.g[i] = u.g[i] - w.g[i];
  for (int k = 0; k < N * N; ++k) r.h[k] = u.h[k] - w.h[k];
  return r;
}
template <int N>
Dual2<N> operator+(const Dual2<N>& u, double c) {
  Dual2<N> r = u;
  r.v += c;
  return r;
}
template <int N>
Dual2<N> operator+(double c, const Dual2<N>& u) {
  return u + c;
}
template <int N>
Dual2<N> operator-(const Dual2<N>& u, double c) {
  return u + (-c);
}
template <int N>
Dual2<N> operator-(double c, const Dual2<N>& u) {
  return (-u) + c;
}

template <int N>
Dual2<N> operator*(const Dual2<N>& u, double c) {
  Dual2<N> r(u.v * c);
  for (int i = 0; i < N; ++i) r.g[i] = c * u.g[i];
  for (int k = 0; k < N * N; ++k) r.h[k] = c * u.h[k];
  return r;
}
template <int N>
Dual2<N> operator*(double c, const Dual2<N>& u) {
  return u * c;
}
template <int N>
Dual2<N> operator*(const Dual2<N>& u, const Dual2<N>& w) {
  Dual2<N> r(u.v * w.v);
  for (int i = 0; i < N; ++i) r.g[i] = u.v * w.g[i] + w.v * u.g[i];
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      const int k = i * N + j;
      r.h[k] = u.v * w.h[k] + w.v * u.h[k] + u.g[i] * w.g[j] + w.g[i] * u.g[j];
    }
  return r;
}

/// 1/u: φ' = −1/u², φ'' = 2/u³.
template <int N>
Dual2<N> reciprocal(const Dual2<N>& u) {
  const double r = 1.0 / u.v;
  return chain(u, r, -r * r, 2.0 * r * r * r);
}
inline double reciprocal(double u) { return 1.0 / u; }

// Divisions compute the value with a true division, so that a Dual2 evaluation returns
// bit-for-bit the value of the same code run in double.
/// q = u/w: g = (g_u − q·g_w)/w,  H = (H_u − q·H_w − g_q g_wᵀ − g_w g_qᵀ)/w.
template <int N>
Dual2<N> operator/(const Dual2<N>& u, const Dual2<N>& w) {
  const double r = 1.0 / w.v;
  Dual2<N> q(u.v / w.v);
  for (int i = 0; i < N; ++i) q.g[i] = (u.g[i] - q.v * w.g[i]) * r;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      const int k = i * N + j;
      q.h[k] = (u.h[k] - q.v * w.h[k] - q.g[i] * w.g[j] - w.g[i] * q.g[j]) * r;
    }
  return q;
}
template <int N>
Dual2<N> operator/(const Dual2<N>& u, double c) {
  Dual2<N> r(u.v / c);
  for (int i = 0; i < N; ++i) r.g[i] = u.g[i] / c;
  for (int k = 0; k < N * N; ++k) r.h[k] = u.h[k] / c;
  return r;
}
/// c/u: φ' = −c/u², φ'' = 2c/u³.
template <int N>
Dual2<N> operator/(double c, const Dual2<N>& u) {
  const double q = c / u.v, r = 1.0 / u.v;
  return chain(u, q, -q * r, 2.0 * q * r * r);
}

template <int N>
Dual2<N>& operator+=(Dual2<N>& u, const Dual2<N>& w) {
  return u = u + w;
}
template <int N>
Dual2<N>& operator+=(Dual2<N>& u, double c) {
  u.v += c;
  return u;
}

template <int N>
Dual2<N> exp(const Dual2<N>& u) {
  const double e = std::exp(u.v);
  return chain(u, e, e, e);
}
template <int N>
Dual2<N> log(const Dual2<N>& u) {
  const double r = 1.0 / u.v;
  return chain(u, std::log(u.v), r, -r * r);
}
template <int N>
Dual2<N> sqrt(const Dual2<N>& u) {
  const double s = std::sqrt(u.v);
  return chain(u, s, 0.5 / s, -0.25 / (s * u.v));
}
template <int N>
Dual2<N> sinh(const Dual2<N>& u) {
  const double s = std::sinh(u.v), c = std::cosh(u.v);
  return chain(u, s, c, s);
}
/// asinh(u) = ln(u + √(u² + 1)): φ' = 1/√(1 + u²), φ'' = −u/(1 + u²)^{3/2}.
template <int N>
Dual2<N> asinh(const Dual2<N>& u) {
  const double q = 1.0 / std::sqrt(1.0 + u.v * u.v);
  return chain(u, std::asinh(u.v), q, -u.v * q * q * q);
}
/// tanh: φ' = 1 − t², φ'' = −2t(1 − t²).
template <int N>
Dual2<N> tanh(const Dual2<N>& u) {
  const double t = std::tanh(u.v), s = 1.0 - t * t;
  return chain(u, t, s, -2.0 * t * s);
}

/// Embeds a one-variable Dual2<1> in the variable number i of Dual2<N> (sub-expression reuse:
/// quantities that depend on a single variable are computed once in Dual2<1>, then lifted).
template <int N>
Dual2<N> lift(const Dual2<1>& u, int i) {
  Dual2<N> r(u.v);
  r.g[i] = u.g[0];
  r.h[i * N + i] = u.h[0];
  return r;
}

}  // namespace musco

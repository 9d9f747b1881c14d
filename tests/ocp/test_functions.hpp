#pragma once
// Nonlinear OcpFunctions with hand-written derivatives for the tests, over the per-point
// variables z = [θ, ω, y | u | ζ] (3 states, 1 control, 1 algebraic).
#include <cmath>

#include "ocp/ocp_function.hpp"

namespace musco::testing {

enum : int { kTheta = 0, kOmega = 1, kY = 2, kU = 3, kZeta = 4, kNz = 5 };

// f = [ω, −sin θ + u cos θ, ζ]   (ẏ = ζ: an implicit-derivative state)
class PendulumDynamics : public OcpFunction {
 public:
  PendulumDynamics() : OcpFunction("pendulum dynamics", kNz, 3) {
    setSparsity({{0, kOmega}, {1, kTheta}, {1, kU}, {2, kZeta}}, {{kTheta, kTheta}, {kU, kTheta}});
  }
  void calc(const PointContext&, const double* z, double* f) const override {
    f[0] = z[kOmega];
    f[1] = -std::sin(z[kTheta]) + z[kU] * std::cos(z[kTheta]);
    f[2] = z[kZeta];
  }
  void calcJacobian(const PointContext&, const double* z, double* j) const override {
    j[0] = 1;
    j[1] = -std::cos(z[kTheta]) - z[kU] * std::sin(z[kTheta]);
    j[2] = std::cos(z[kTheta]);
    j[3] = 1;
  }
  void calcHessian(const PointContext&, const double* z, const double* w,
                   double* h) const override {
    h[0] = w[1] * (std::sin(z[kTheta]) - z[kU] * std::cos(z[kTheta]));
    h[1] = -w[1] * std::sin(z[kTheta]);
  }
};

// g = ζ − u² + y θ   (the implicit residual of ẏ = u² − yθ)
class ImplicitResidual : public OcpFunction {
 public:
  ImplicitResidual() : OcpFunction("implicit residual", kNz, 1) {
    setSparsity({{0, kZeta}, {0, kU}, {0, kY}, {0, kTheta}}, {{kU, kU}, {kY, kTheta}});
  }
  void calc(const PointContext&, const double* z, double* g) const override {
    g[0] = z[kZeta] - z[kU] * z[kU] + z[kY] * z[kTheta];
  }
  void calcJacobian(const PointContext&, const double* z, double* j) const override {
    j[0] = 1;
    j[1] = -2 * z[kU];
    j[2] = z[kTheta];
    j[3] = z[kY];
  }
  void calcHessian(const PointContext&, const double*, const double* w, double* h) const override {
    h[0] = -2 * w[0];
    h[1] = w[0];
  }
};

// L = θ² ω² + exp(0.1 y) + t u  (depends on the context's time, as precomputed data would)
class NonlinearCost : public OcpFunction {
 public:
  NonlinearCost() : OcpFunction("nonlinear cost", kNz, 1) {
    setSparsity({{0, kTheta}, {0, kOmega}, {0, kY}, {0, kU}},
                {{kTheta, kTheta}, {kOmega, kTheta}, {kOmega, kOmega}, {kY, kY}});
  }
  void calc(const PointContext& c, const double* z, double* L) const override {
    const double t = z[kTheta], o = z[kOmega];
    L[0] = t * t * o * o + std::exp(0.1 * z[kY]) + c.time * z[kU];
  }
  void calcJacobian(const PointContext& c, const double* z, double* j) const override {
    const double t = z[kTheta], o = z[kOmega];
    j[0] = 2 * t * o * o;
    j[1] = 2 * t * t * o;
    j[2] = 0.1 * std::exp(0.1 * z[kY]);
    j[3] = c.time;
  }
  void calcHessian(const PointContext&, const double* z, const double* w,
                   double* h) const override {
    const double t = z[kTheta], o = z[kOmega];
    h[0] = 2 * o * o * w[0];
    h[1] = 4 * t * o * w[0];
    h[2] = 2 * t * t * w[0];
    h[3] = 0.01 * std::exp(0.1 * z[kY]) * w[0];
  }
};

// V = [θ_0 ω_N + y_0²,  u_0 − u_N] over [z_0 | z_N]
class NonlinearEndpoint : public OcpFunction {
 public:
  NonlinearEndpoint() : OcpFunction("nonlinear endpoint", 2 * kNz, 2) {
    setSparsity({{0, kTheta}, {0, kNz + kOmega}, {0, kY}, {1, kU}, {1, kNz + kU}},
                {{kNz + kOmega, kTheta}, {kY, kY}});
  }
  void calc(const PointContext&, const double* z, double* v) const override {
    v[0] = z[kTheta] * z[kNz + kOmega] + z[kY] * z[kY];
    v[1] = z[kU] - z[kNz + kU];
  }
  void calcJacobian(const PointContext&, const double* z, double* j) const override {
    j[0] = z[kNz + kOmega];
    j[1] = z[kTheta];
    j[2] = 2 * z[kY];
    j[3] = 1;
    j[4] = -1;
  }
  void calcHessian(const PointContext&, const double*, const double* w, double* h) const override {
    h[0] = w[0];
    h[1] = 2 * w[0];
  }
};

}  // namespace musco::testing

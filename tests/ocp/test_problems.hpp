#pragma once
// Known-answer optimal control problems shared by the ocp, transcription and nlp tests.
#include <cmath>
#include <memory>

#include "ocp/goals/final_time_goal.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/ocp_problem.hpp"
#include "ocp/sum_of_squares.hpp"
#include "test_functions.hpp"

namespace musco::testing {

// x' = v, v' = u on [0, 1], x(0) = 0, x(1) = 1, v(0) = v(1) = 0, min ∫u² dt.
// Exact: u = 6 − 12t, v = 6t − 6t², x = 3t² − 2t³, J = 12.   z = [x, v | u]
inline OcpProblem doubleIntegrator(double distance = 1.0, Bounds control = {}) {
  OcpProblem p(0.0, 1.0);
  p.addState({"x", {}, Bounds::fixed(0), Bounds::fixed(distance), 0.0});
  p.addState({"v", {}, Bounds::fixed(0), Bounds::fixed(0), 0.0});
  p.addControl({"u", control, {}, {}, 0.0});
  p.setDynamics(std::make_shared<LinearFunction>(
      "double integrator", 3, 2, std::vector<LinearTerm>{{0, 1, 1.0}, {1, 2, 1.0}}));
  p.addCost(std::make_shared<SumOfSquares>("effort", 3, std::vector<SquaredTerm>{{2, 1.0, 0.0}}));
  return p;
}

// The double integrator with x(0), x(1) free and the endpoint constraints
// x(1) − x(0) = 1, x(0) + x(1) = 0: exact x = 3t² − 2t³ − ½, u = 6 − 12t, J = 12.
inline OcpProblem linkedDoubleIntegrator() {
  OcpProblem p(0.0, 1.0);
  p.addState({"x", {}, {}, {}, 0.0});
  p.addState({"v", {}, Bounds::fixed(0), Bounds::fixed(0), 0.0});
  p.addControl({"u", {}, {}, {}, 0.0});
  p.setDynamics(std::make_shared<LinearFunction>(
      "double integrator", 3, 2, std::vector<LinearTerm>{{0, 1, 1.0}, {1, 2, 1.0}}));
  p.addCost(std::make_shared<SumOfSquares>("effort", 3, std::vector<SquaredTerm>{{2, 1.0, 0.0}}));
  // inputs [x0 v0 u0 | xN vN uN]
  p.addEndpointConstraint(
      std::make_shared<LinearFunction>(
          "x link", 6, 2,
          std::vector<LinearTerm>{{0, 3, 1.0}, {0, 0, -1.0}, {1, 0, 1.0}, {1, 3, 1.0}}),
      {1.0, 0.0}, {1.0, 0.0});
  return p;
}

// State y with implicit derivative ζ (ẏ = ζ) and the path constraint ζ − (−y + u) = 0, i.e.
// ẏ = −y + u, y(0) = 1, y(1) = 0, min ∫u² dt.   z = [y | u | ζ]
// Exact: K = 2/(1 − e²), u = K eᵗ, y = −(K/2) e² e⁻ᵗ + (K/2) eᵗ, J = 2/(e² − 1).
inline OcpProblem implicitFirstOrder(bool atMidpoints) {
  OcpProblem p(0.0, 1.0);
  p.addState({"y", {}, Bounds::fixed(1), Bounds::fixed(0), 0.5});
  p.addControl({"u", {}, {}, {}, 0.0});
  p.addAlgebraic({"zeta", {-1000, 1000}, {}, {}, 0.0});
  p.setDynamics(
      std::make_shared<LinearFunction>("implicit y", 3, 1, std::vector<LinearTerm>{{0, 2, 1.0}}));
  p.addPathConstraint(
      std::make_shared<LinearFunction>(
          "y residual", 3, 1, std::vector<LinearTerm>{{0, 2, 1.0}, {0, 0, 1.0}, {0, 1, -1.0}}),
      atMidpoints);
  p.addCost(std::make_shared<SumOfSquares>("effort", 3, std::vector<SquaredTerm>{{1, 1.0, 0.0}}));
  return p;
}
inline double implicitFirstOrderK() { return 2.0 / (1.0 - std::exp(2.0)); }
inline double implicitFirstOrderY(double t) {
  const double K = implicitFirstOrderK();
  return -0.5 * K * std::exp(2.0) * std::exp(-t) + 0.5 * K * std::exp(t);
}
inline double implicitFirstOrderU(double t) { return implicitFirstOrderK() * std::exp(t); }
inline double implicitFirstOrderJ() { return 2.0 / (std::exp(2.0) - 1.0); }

// Every kind of function, nonlinear, over z = [θ, ω, y | u | ζ], for derivative checks.
inline OcpProblem nonlinearProblem() {
  OcpProblem p(0.2, 1.3);
  p.addState({"theta", {-3, 3}, Bounds::fixed(0.1), {}, 0.2});
  p.addState({"omega", {}, {}, Bounds{-1, 1}, 0.1});
  p.addState({"y", {}, {}, {}, 0.3});
  p.addControl({"u", {-2, 2}, {}, {}, 0.4});
  p.addAlgebraic({"zeta", {-1000, 1000}, {}, {}, 0.0});
  p.setDynamics(std::make_shared<PendulumDynamics>());
  p.addPathConstraint(std::make_shared<ImplicitResidual>(), true);
  p.addPathConstraint(
      std::make_shared<LinearFunction>("theta plus u", kNz, 1,
                                       std::vector<LinearTerm>{{0, kTheta, 1.0}, {0, kU, 1.0}}),
      {-1.0}, {5.0}, false);
  p.addCost(std::make_shared<SumOfSquares>(
                "effort", kNz, std::vector<SquaredTerm>{{kU, 1.0, 0.0}, {kZeta, 0.01, 0.0}}),
            0.5);
  p.addCost(std::make_shared<NonlinearCost>(), 2.0);
  p.addEndpointConstraint(std::make_shared<NonlinearEndpoint>(), {-1.0, 0.0}, {1.0, 0.0});
  return p;
}

// The brachistochrone (Moco's testMocoAnalytic form): a bead sliding without friction under
// gravity g, states x, y (down), v; control θ (the direction of motion below the horizontal):
//   ẋ = v cos θ,  ẏ = v sin θ,  v̇ = g sin θ.      z = [x, y, v | θ | t_f]
class BrachistochroneDynamics : public OcpFunction {
 public:
  static constexpr double g = 9.81;
  BrachistochroneDynamics() : OcpFunction("brachistochrone", 5, 3) {
    setSparsity({{0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}, {{3, 2}, {3, 3}});
  }
  bool dependsOnTime() const override { return false; }
  void calc(const PointContext&, const double* z, double* f) const override {
    f[0] = z[2] * std::cos(z[3]);
    f[1] = z[2] * std::sin(z[3]);
    f[2] = g * std::sin(z[3]);
  }
  void calcJacobian(const PointContext&, const double* z, double* j) const override {
    const double c = std::cos(z[3]), s = std::sin(z[3]);
    j[0] = c;
    j[1] = -z[2] * s;
    j[2] = s;
    j[3] = z[2] * c;
    j[4] = g * c;
  }
  void calcHessian(const PointContext&, const double* z, const double* w,
                   double* h) const override {
    const double c = std::cos(z[3]), s = std::sin(z[3]);
    h[0] = -w[0] * s + w[1] * c;                               // (θ, v)
    h[1] = -w[0] * z[2] * c - w[1] * z[2] * s - w[2] * g * s;  // (θ, θ)
  }
};

// Minimum time to x(t_f) = 1 with y(t_f) free, from rest at the origin: the cycloid
// x = r(φ − sin φ), y = r(1 − cos φ), φ = √(g/r)·t, arriving horizontally at φ = π, so r = 1/π,
// t_f = π √(r/g) = √(π/g) = 0.565915 s, and the path turns from vertical to horizontal at a
// constant rate: θ(t) = π/2 − (π/2)·t/t_f.
inline double brachistochroneTime() { return std::sqrt(M_PI / BrachistochroneDynamics::g); }
inline OcpProblem brachistochrone() {
  OcpProblem p(0.0, 1.0);  // t_f guess 1 s
  p.addState({"x", {0, 2}, Bounds::fixed(0), Bounds::fixed(1), 0.5});
  p.addState({"y", {-1, 2}, Bounds::fixed(0), {}, 0.3});
  p.addState({"v", {-10, 10}, Bounds::fixed(0), {}, 1.0});
  p.addControl({"theta", {-M_PI, M_PI}, {}, {}, 0.0});
  p.setFreeFinalTime({0.1, 5.0});
  p.setDynamics(std::make_shared<BrachistochroneDynamics>());
  p.addCost(std::make_shared<FinalTimeGoal>(5));
  return p;
}

// A unit mass moved by a force |F| ≤ 1 from rest at 0 to rest at d in minimum time: bang-bang,
// F = +1 for t < t_f/2 and −1 after, t_f = 2√d.        z = [x, v | F | t_f]
inline OcpProblem slidingMassMinimumTime(double distance = 1.0) {
  OcpProblem p(0.0, 1.5);  // t_f guess 1.5 s
  p.addState({"x", {-5, 5}, Bounds::fixed(0), Bounds::fixed(distance), 0.5});
  p.addState({"v", {-5, 5}, Bounds::fixed(0), Bounds::fixed(0), 0.5});
  p.addControl({"F", {-1, 1}, {}, {}, 0.0});
  p.setFreeFinalTime({0.1, 10.0});
  p.setDynamics(std::make_shared<LinearFunction>(
      "sliding mass", 4, 2, std::vector<LinearTerm>{{0, 1, 1.0}, {1, 2, 1.0}}));
  p.addCost(std::make_shared<FinalTimeGoal>(4));
  return p;
}

}  // namespace musco::testing

// Known-answer problems (architecture.md habit 7) solved with Ipopt through both
// transcriptions; the errors against the closed forms are printed, and their fall with mesh
// refinement is checked against the schemes' orders.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "../ocp/test_problems.hpp"
#include "nlp/ipopt_solver.hpp"
#include "solved_problem.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {
namespace {

Solved solve(const OcpProblem& problem, Scheme scheme, int intervals, bool interpolate = false) {
  TranscriptionOptions options;
  options.scheme = scheme;
  options.numIntervals = intervals;
  options.interpolateMidpointControls = interpolate;
  return solveProblem(problem, options);
}

const char* name(Scheme s) { return toString(s); }

// (a) double integrator: x = 3t² − 2t³, u = 6 − 12t, J = 12.
TEST(KnownAnswer, DoubleIntegrator) {
  const OcpProblem problem = doubleIntegrator();
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    double previous = 0, previousJ = 0, previousU = 0;
    for (int n : {5, 10, 20, 40}) {
      const Solved s = solve(problem, scheme, n);
      ASSERT_TRUE(s.result.success) << s.result.statusText;
      const auto& t = s.transcription->gridTimes();
      double ex = 0, eu = 0;
      for (size_t k = 0; k < t.size(); ++k) {
        ex = std::max(ex, std::abs(s.Z(k, 0) - (3 * t[k] * t[k] - 2 * t[k] * t[k] * t[k])));
        eu = std::max(eu, std::abs(s.Z(k, 2) - (6 - 12 * t[k])));
      }
      const double eJ = std::abs(s.result.objective - 12.0);
      std::printf(
          "double integrator %-16s n %3d  iter %2d  |x err| %.2e  |u err| %.2e  |J-12| %.2e%s\n",
          name(scheme), n, s.result.iterations, ex, eu, eJ,
          previous > 0 ? fmt::format("  order(x) {:.2f}", std::log2(previous / ex)).c_str() : "");
      if (scheme == Scheme::HermiteSimpson) {
        // Cubic x and linear u: Hermite interpolation and Simpson's rule are exact.
        EXPECT_LT(ex, 1e-8);
        EXPECT_LT(eu, 1e-7);
        EXPECT_LT(eJ, 1e-7);
      } else {
        // J and x converge at second order (x only asymptotically: 1.3, 1.75, 1.88 here); the
        // u error sits at the end points (the weakly damped alternating mode of trapezoidal
        // controls) and falls slower than first order (0.57, 0.39, 0.25, 0.14 measured).
        if (previous > 0) {
          EXPECT_GT(std::log2(previousJ / eJ), 1.9);
          EXPECT_GT(std::log2(previous / ex), n < 40 ? 1.2 : 1.8);
        }
        EXPECT_LT(eJ, 60.0 / (n * n));
        if (previous > 0) {
          EXPECT_LT(eu, 0.8 * previousU);
        }
      }
      previousU = eu;
      previous = ex;
      previousJ = eJ;
      ASSERT_EQ(s.result.objectiveTerms.size(), 1u);
      EXPECT_DOUBLE_EQ(s.result.objectiveTerms[0].second, s.result.objective);
    }
  }
}

// (b) implicit derivative ζ with path constraint ζ + y − u = 0 (ẏ = −y + u).
TEST(KnownAnswer, ImplicitDerivativeWithPathConstraint) {
  // Hermite–Simpson with the residual at midpoints too: with it at mesh points only, the
  // midpoint control would appear in the cost alone and drop to zero.
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    const OcpProblem problem = implicitFirstOrder(scheme == Scheme::HermiteSimpson);
    double previousY = 0, previousJ = 0;
    for (int n : {4, 8, 16, 32}) {
      const Solved s = solve(problem, scheme, n);
      ASSERT_TRUE(s.result.success) << s.result.statusText;
      const auto& t = s.transcription->gridTimes();
      double ey = 0, eu = 0, ez = 0;
      for (size_t k = 0; k < t.size(); ++k) {
        ey = std::max(ey, std::abs(s.Z(k, 0) - implicitFirstOrderY(t[k])));
        eu = std::max(eu, std::abs(s.Z(k, 1) - implicitFirstOrderU(t[k])));
        ez = std::max(ez, std::abs(s.Z(k, 2) - (s.Z(k, 1) - s.Z(k, 0))));
      }
      const double eJ = std::abs(s.result.objective - implicitFirstOrderJ());
      std::printf("implicit first order %-16s n %3d  |y err| %.2e  |u err| %.2e  |J err| %.2e%s\n",
                  name(scheme), n, ey, eu, eJ,
                  previousY > 0 ? fmt::format("  order(y) {:.2f} order(J) {:.2f}",
                                              std::log2(previousY / ey), std::log2(previousJ / eJ))
                                      .c_str()
                                : "");
      EXPECT_LT(ez, 1e-8);  // the path constraint holds at every grid point
      // Trapezoidal: y second order, u first order (end points), J below C/n² but not
      // monotone in its order before n = 32 (1.75, 1.01, 1.67, 1.85 measured). Hermite–Simpson:
      // y and J fourth order, u second order.
      if (previousY > 0) {
        EXPECT_GT(std::log2(previousY / ey), scheme == Scheme::Trapezoidal ? 1.75 : 3.5);
        if (scheme == Scheme::HermiteSimpson) {
          EXPECT_GT(std::log2(previousJ / eJ), 3.8);
        }
      }
      EXPECT_LT(eu, scheme == Scheme::Trapezoidal ? 0.5 / n : 0.1 / (n * n));
      EXPECT_LT(eJ, scheme == Scheme::Trapezoidal ? 0.02 / (n * n) : 0.002 / (n * n * n * n));
      previousY = ey;
      previousJ = eJ;
    }
  }
}

// (c) endpoint links x(1) − x(0) = 1, x(0) + x(1) = 0: x = 3t² − 2t³ − ½, J = 12.
TEST(KnownAnswer, EndpointLinkingConstraint) {
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    const Solved s = solve(linkedDoubleIntegrator(), scheme, 20);
    ASSERT_TRUE(s.result.success) << s.result.statusText;
    const int last = static_cast<int>(s.Z.rows()) - 1;
    std::printf("linked %-16s x(0) %.10f x(1) %.10f J %.8f\n", name(scheme), s.Z(0, 0),
                s.Z(last, 0), s.result.objective);
    EXPECT_NEAR(s.Z(0, 0), -0.5, 1e-8);
    EXPECT_NEAR(s.Z(last, 0), 0.5, 1e-8);
    EXPECT_NEAR(s.result.objective, 12.0, scheme == Scheme::Trapezoidal ? 0.15 : 1e-7);
  }
}

// (d) bounds active: reach x(1) = 0.2 with |u| ≤ 1. Without the bound u = 1.2 − 2.4t; with it
// u = sat(a(1 − 2t)) (the bound-clipped linear costate), a found from x(1) = ∫(1 − t)u dt.
TEST(KnownAnswer, ControlBoundsActive) {
  const double d = 0.2;
  auto distance = [](double a) {
    const int N = 200000;
    double sum = 0;
    for (int k = 0; k < N; ++k) {
      const double t = (k + 0.5) / N;
      sum += (1 - t) * std::clamp(a * (1 - 2 * t), -1.0, 1.0) / N;
    }
    return sum;
  };
  double lo = 1, hi = 100;
  for (int it = 0; it < 60; ++it) (distance(0.5 * (lo + hi)) < d ? lo : hi) = 0.5 * (lo + hi);
  const double a = 0.5 * (lo + hi);
  const double ts = 0.5 * (1 - 1 / a);  // saturation ends
  // ∫u² = 2 ts (saturated) + ∫_{ts}^{1−ts} a²(1 − 2t)² dt = 2 ts + a²(1 − 2ts)³/3
  const double J = 2 * ts + a * a * std::pow(1 - 2 * ts, 3) / 3.0;
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    const Solved s = solve(doubleIntegrator(d, {-1.0, 1.0}), scheme, 40, true);
    ASSERT_TRUE(s.result.success) << s.result.statusText;
    double umax = 0, eu = 0;
    const auto& t = s.transcription->gridTimes();
    for (size_t k = 0; k < t.size(); ++k) {
      umax = std::max(umax, std::abs(s.Z(k, 2)));
      eu = std::max(eu, std::abs(s.Z(k, 2) - std::clamp(a * (1 - 2 * t[k]), -1.0, 1.0)));
    }
    std::printf("bounded %-16s a %.4f  u(0) %.6f  max|u| %.6f  |u err| %.2e  J %.6f (exact %.6f)\n",
                name(scheme), a, s.Z(0, 2), umax, eu, s.result.objective, J);
    EXPECT_LE(umax, 1.0 + 1e-8);
    EXPECT_NEAR(s.Z(0, 2), 1.0, 1e-6);  // the bound is active at the start
    EXPECT_LT(eu, 0.05);
    EXPECT_NEAR(s.result.objective, J, 5e-3);
    if (scheme == Scheme::HermiteSimpson) {  // interpolated midpoint controls
      for (int k = 1; k < s.Z.rows(); k += 2) {
        EXPECT_NEAR(s.Z(k, 2), 0.5 * (s.Z(k - 1, 2) + s.Z(k + 1, 2)), 1e-8);
      }
    }
  }
}

}  // namespace
}  // namespace musco::testing

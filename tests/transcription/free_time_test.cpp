// Free final time (ocp/ocp_problem.hpp setFreeFinalTime, ocp/time_scaled_function.hpp) on
// problems with closed forms, through both transcriptions: the bang-bang minimum-time sliding
// mass (t_f = 2√d) and the brachistochrone (t_f = √(π/g)). The errors are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../ocp/test_problems.hpp"
#include "nlp/ipopt_solver.hpp"
#include "solved_problem.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {
namespace {

struct FreeSolved : Solved {
  double finalTime = 0;
};

FreeSolved solve(const OcpProblem& problem, Scheme scheme, int intervals) {
  TranscriptionOptions options;
  options.scheme = scheme;
  options.numIntervals = intervals;
  FreeSolved s;
  static_cast<Solved&>(s) = solveProblem(problem, options);
  s.finalTime = s.transcription->calcGridTimes(s.result.x.data()).back();
  return s;
}

TEST(FreeFinalTime, SlidingMassMinimumTimeIsBangBang) {
  const OcpProblem problem = slidingMassMinimumTime(1.0);
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    const FreeSolved s = solve(problem, scheme, 40);
    ASSERT_TRUE(s.result.success) << s.result.statusText;
    const double error = std::abs(s.finalTime - 2.0);
    // The final-time parameter is the same at every grid point, and the objective is t_f.
    for (int k = 0; k < s.Z.rows(); ++k) EXPECT_NEAR(s.Z(k, 3), s.finalTime, 1e-9);
    EXPECT_NEAR(s.result.objective, s.finalTime, 1e-9);
    // Bang-bang: F = +1 on the first half, −1 on the second, away from the switch.
    const std::vector<double> t = s.transcription->calcGridTimes(s.result.x.data());
    double worstF = 0;
    for (size_t k = 0; k < t.size(); ++k) {
      if (std::abs(t[k] - 1.0) < 0.1) continue;
      worstF = std::max(worstF, std::abs(s.Z(k, 2) - (t[k] < 1.0 ? 1.0 : -1.0)));
    }
    std::printf(
        "sliding mass minimum time %-16s 40 intervals: t_f %.10f (exact 2, error %.2e), "
        "|F − bang-bang| %.2e away from the switch, %d iterations\n",
        toString(scheme), s.finalTime, error, worstF, s.result.iterations);
    // Hermite–Simpson is exact for the piecewise-quadratic x (measured 1e-8); trapezoidal misses
    // by 1/(2n²) (measured 1.25e-3 at n = 40).
    EXPECT_LT(error, scheme == Scheme::HermiteSimpson ? 1e-7 : 1.3e-3);
    EXPECT_LT(worstF, 1e-5);
  }
}

TEST(FreeFinalTime, BrachistochroneMatchesTheCycloid) {
  const OcpProblem problem = brachistochrone();
  const double exact = brachistochroneTime();
  for (Scheme scheme : {Scheme::Trapezoidal, Scheme::HermiteSimpson}) {
    double previous = 0;
    for (int n : {10, 20, 40}) {
      const FreeSolved s = solve(problem, scheme, n);
      ASSERT_TRUE(s.result.success) << s.result.statusText;
      const double error = std::abs(s.finalTime - exact);
      const std::vector<double> t = s.transcription->calcGridTimes(s.result.x.data());
      double worstTheta = 0;
      for (size_t k = 0; k < t.size(); ++k)
        worstTheta =
            std::max(worstTheta, std::abs(s.Z(k, 3) - (M_PI / 2 - M_PI / 2 * t[k] / s.finalTime)));
      std::printf(
          "brachistochrone %-16s n %2d: t_f %.10f (exact %.10f, error %.2e%s), "
          "|θ error| %.2e, %d iterations\n",
          toString(scheme), n, s.finalTime, exact, error,
          previous > 0 ? (", order " + std::to_string(std::log2(previous / error))).c_str() : "",
          worstTheta, s.result.iterations);
      // Measured: Hermite–Simpson t_f at fourth order (1.65e-7 at n = 10, then orders 4.00, 4.00),
      // θ at second (1.02e-3, 2.6e-4, 6.4e-5); trapezoidal t_f at second (4.96e-4, orders 1.88,
      // 1.94), θ at first (7.8e-2, 3.9e-2, 2.0e-2).
      const double r = 10.0 / n;
      if (scheme == Scheme::HermiteSimpson) {
        EXPECT_LT(error, 2e-7 * r * r * r * r);
        EXPECT_LT(worstTheta, 0.11 / (n * n));
      } else {
        EXPECT_LT(error, 6e-4 * r * r);
        EXPECT_LT(worstTheta, 0.8 / n);
      }
      if (previous > 0) {
        EXPECT_GT(std::log2(previous / error), scheme == Scheme::HermiteSimpson ? 3.8 : 1.8);
      }
      previous = error;
    }
  }
}

}  // namespace
}  // namespace musco::testing

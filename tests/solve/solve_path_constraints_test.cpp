// Path constraints declared in the problem file ([path-constraints.<name>], docs/solve.md), on
// the sliding block of solve_test_util.hpp (q̈ = x), moved 1 m from rest to rest in 1 s.
#include <gtest/gtest.h>

#include <cstdio>

#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::headerNumber;
using test::kSliderSpeed;
using test::kSliderValue;
using test::sliderProblem;
using test::solveProblem;
using test::TempDir;

const std::string kRestToRest = std::string("\"") + kSliderValue +
                                "\" = { initial = 0, final = 1 }\n\"" + kSliderSpeed +
                                "\" = { initial = 0, final = 0 }\n";
const std::string kEffort = "[goals.effort]\ntype = \"control-effort\"\n";

TEST(SolvePathConstraints, ASpeedLimitHasItsClosedForm) {
  // u ≤ V = 1.2 (the free optimum peaks at 1.5): accelerate for τ with a linear push to V at zero
  // push, cruise, decelerate; d = V T − 2Vτ/3 gives τ = 3(VT − d)/(2V) = 0.25 s (a mesh point
  // at 20 intervals: the solution is piecewise cubic there), ∫x² = 8V²/(3τ) = 15.36.
  TempDir dir;
  std::string problem = sliderProblem(dir, "final = 1", kRestToRest,
                                      kEffort +
                                          "[path-constraints.limit]\ntype = \"linear\"\n"
                                          "terms = { \"/jointset/slider/x/speed\" = 1 }\n"
                                          "bounds = [-inf, 1.2]\nat-midpoints = true\n");
  problem.replace(problem.find("num-intervals = 10"), 18, "num-intervals = 20");
  const Table s = solveProblem(dir, "limit", problem);
  ASSERT_GT(s.numRows(), 0);
  const double peak = s.column(kSliderSpeed).maxCoeff();
  std::printf("speed limit 1.2: objective %.10f (closed form 15.36), peak speed %.10f\n",
              headerNumber(s, "objective"), peak);
  EXPECT_NEAR(headerNumber(s, "objective"), 15.36, 1e-6);
  // Ipopt relaxes constraint bounds by bound_relax_factor (1e-8, relative): the peak is 1.2
  // within that.
  EXPECT_LE(peak, 1.2 * (1 + 2e-8));
}

TEST(SolvePathConstraints, AControlBoundAsAPathConstraintIsTheBound) {
  // |x| ≤ 5 as a path constraint at every grid point is the variable bound [−5, 5]; the free
  // optimum needs |x| = 6 at the ends, so the bound is active.
  TempDir dir;
  const Table bound = solveProblem(
      dir, "bound",
      sliderProblem(dir, "final = 1", kRestToRest + "\"/forceset/push\" = [-5, 5]\n", kEffort));
  const Table path =
      solveProblem(dir, "path",
                   sliderProblem(dir, "final = 1", kRestToRest,
                                 kEffort + "[path-constraints.push]\ntype = \"linear\"\n"
                                           "terms = { \"/forceset/push\" = 1 }\nbounds = [-5, 5]\n"
                                           "at-midpoints = true\n"));
  ASSERT_GT(bound.numRows() * path.numRows(), 0);
  const double a = headerNumber(bound, "objective"), b = headerNumber(path, "objective");
  std::printf("push within ±5: as bounds %.12f, as a path constraint %.12f (free optimum 12)\n", a,
              b);
  EXPECT_GT(a, 12.0 + 1e-3);  // active
  // Both within Ipopt's bound relaxation (bound_relax_factor 1e-8, relative) of each other.
  EXPECT_NEAR(a, b, 2e-8 * a);
  EXPECT_LE(path.column("/forceset/push").cwiseAbs().maxCoeff(), 5 * (1 + 2e-8));
}

}  // namespace
}  // namespace musco

// docs/scaling.md's lever for the rajagopal80 study: the static-optimization initial guess.
// Fewer iterations only because the automatic objective scaling (nlp/ipopt_solver.hpp) falls
// to 1 from a guess whose objective is already near J*, so Ipopt stops farther from the
// optimum; at the default run's scaling it takes as many iterations as the default guess.
#include <gtest/gtest.h>

#include <cstdio>

#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"

namespace musco {
namespace {

SolveResult solveStudy(const std::string& guess, std::optional<double> scaling,
                       double tolerance = 1e-3) {
  InverseOptions o = test::rajagopal80Study();
  o.initialGuess = guess;
  o.objectiveScaling = scaling;
  o.tolerance = o.constraintTolerance = tolerance;
  const auto c = prepareInverse(o);
  return solveInverse(*c).result;
}

TEST(StaticOptimizationGuessLever, Rajagopal80StudyStopsEarlierOnlyByStoppingFarther) {
  const SolveResult base = solveStudy("bounds", std::nullopt);
  const SolveResult so = solveStudy("static-optimization", std::nullopt);
  const SolveResult soScaled = solveStudy("static-optimization", base.objectiveScaling);
  const SolveResult optimum = solveStudy("bounds", std::nullopt, 1e-8);
  for (const SolveResult* r : {&base, &so, &soScaled, &optimum}) ASSERT_TRUE(r->success);
  std::printf(
      "default %d iterations %.4f (scaling %.2f); SO %d iterations %.4f (scaling %.2f); SO at "
      "the default scaling %d iterations %.4f; optimum (1e-8) %d iterations %.4f\n",
      base.iterations, base.objective, base.objectiveScaling, so.iterations, so.objective,
      so.objectiveScaling, soScaled.iterations, soScaled.objective, optimum.iterations,
      optimum.objective);
  // docs/scaling.md (with the inverse's starting barrier 0.01): 23 iterations, 5691.1608,
  // scaling 73.5; 18, 5691.8522, scaling 1; 29, 5691.1608; the optimum 5691.1503 in 42.
  EXPECT_NEAR(base.objective, 5691.1608, 0.005);
  EXPECT_NEAR(base.objectiveScaling, 73.47, 0.05);
  EXPECT_NEAR(base.iterations, 23, 2);
  EXPECT_NEAR(so.objectiveScaling, 1.0, 1e-12);
  EXPECT_NEAR(so.iterations, 18, 2);
  EXPECT_NEAR(so.objective, 5691.8522, 0.05);
  EXPECT_NEAR(soScaled.iterations, 29, 2);
  EXPECT_NEAR(soScaled.objective, 5691.1608, 0.005);
  EXPECT_NEAR(optimum.objective, 5691.1503, 0.002);
  EXPECT_NEAR(optimum.iterations, 42, 3);
}

}  // namespace
}  // namespace musco

// The static-optimization initial guess of the muscle redundancy problem (static_optimization_
// guess.hpp) on the synthetic one-hinge problem: the rigid-tendon force balance holds at every
// grid point, the multiplier condition of min Σa² + Σ w x² holds (one coordinate: a_m / c_m
// equal for every free muscle and equal to w x / g for the reserve), bounds hold, and the
// compliant tendons sit at their equilibrium.
#include "inverse/static_optimization_guess.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "inverse/muscle_redundancy_problem.hpp"
#include "synthetic_problem.hpp"

namespace musco::testing {
namespace {

TEST(StaticOptimizationGuess, BalancesForcesOptimallyOnTheSyntheticHinge) {
  TranscriptionOptions options;
  options.meshInterval = 0.05;
  SyntheticCase c = syntheticCase(options);
  c.actuators[0].weight = 4.0;  // a weighted reserve
  MuscleRedundancyProblem problem(c.muscles, c.actuators, c.data);
  StaticOptimizationGuessReport report;
  const Eigen::MatrixXd guess = staticOptimizationGuess(problem, &report);
  const MuscleRedundancyData& d = problem.getData();
  const MuscleLayout& layout = problem.getLayout();
  ASSERT_EQ(guess.rows(), d.numGridPoints());
  ASSERT_EQ(guess.cols(), layout.numPointVariables());
  EXPECT_EQ(report.numUnconverged, 0);

  double worstBalance = 0, worstRatio = 0, worstEquilibrium = 0;
  int freeMuscles = 0;
  for (int k = 0; k < d.numGridPoints(); ++k) {
    const int reserve = layout.actuatorColumns[0];
    const double x = guess(k, reserve), g = d.actuatorGains[k](0, 0);
    const double multiplier = 2 * 4.0 * x / g;  // ∂(w x²)/∂x = λ g
    double sum = g * x;
    for (int m = 0; m < 3; ++m) {
      const MuscleColumns& col = layout.muscles[m];
      const double a = guess(k, col.activation);
      EXPECT_EQ(a, guess(k, col.excitation));
      const DeGrooteFregly2016Muscle& muscle = problem.getMuscles()[m];
      EXPECT_GE(a, muscle.getMinControl());
      EXPECT_LE(a, muscle.getMaxControl());
      const RigidTendonForce f =
          muscle.calcRigidTendonForceCoefficients(d.muscleLengths(k, m), d.muscleSpeeds(k, m));
      const double cm = d.momentArms[k](0, m) * f.slope;
      sum += d.momentArms[k](0, m) * (f.slope * a + f.offset);
      if (a > muscle.getMinControl() && a < muscle.getMaxControl()) {
        ++freeMuscles;
        worstRatio = std::max(worstRatio, std::abs(2 * a / cm - multiplier) / std::abs(multiplier));
      }
      if (col.normTendonForce >= 0)
        worstEquilibrium = std::max(
            worstEquilibrium,
            std::abs(muscle.calcEquilibriumResidual(d.muscleLengths(k, m), d.muscleSpeeds(k, m), a,
                                                    guess(k, col.normTendonForce), 0.0)));
    }
    worstBalance = std::max(worstBalance, std::abs(sum - d.netForces(k, 0)));
  }
  std::cout << "synthetic hinge, " << d.numGridPoints() << " points: worst balance residual "
            << worstBalance << " N·m, worst multiplier mismatch " << worstRatio << " over "
            << freeMuscles << " free muscle activations, worst tendon equilibrium residual "
            << worstEquilibrium << "\n";
  EXPECT_GT(freeMuscles, d.numGridPoints());  // the flexors are active: the test has teeth
  EXPECT_LT(worstBalance, 1e-8);
  EXPECT_LT(worstRatio, 1e-8);
  EXPECT_LT(worstEquilibrium, 1e-8);
  EXPECT_LT(report.worstResidual, 1e-8);
}

}  // namespace
}  // namespace musco::testing

// The muscle redundancy OCP on a synthetic one-hinge problem: every function's derivatives and
// sparsity, and a converged solve for both transcriptions that satisfies the force balance and
// the tendon equilibrium.
#include "inverse/muscle_redundancy_problem.hpp"

#include <gtest/gtest.h>

#include <random>

#include "nlp/ipopt_solver.hpp"
#include "ocp/function_check.hpp"
#include "synthetic_problem.hpp"
#include "transcription/transcription.hpp"

namespace musco::testing {
namespace {

TranscriptionOptions optionsFor(Scheme scheme) {
  TranscriptionOptions o;
  o.scheme = scheme;
  o.meshInterval = 0.05;
  return o;
}

TEST(MuscleRedundancyProblem, FunctionsHaveExactDerivativesAndDeclaredSparsity) {
  const TranscriptionOptions options = optionsFor(Scheme::HermiteSimpson);
  SyntheticCase c = syntheticCase(options);
  MuscleRedundancyProblem problem(c.muscles, c.actuators, c.data);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.05, 0.95), wide(-2, 2);
  const MuscleLayout& layout = problem.getLayout();
  // Dynamics, force balance, tendon equilibrium, three costs, the initial-activation link.
  ASSERT_EQ(problem.getOcp().functions().size(), 7u);
  for (const OcpFunction* f : problem.getOcp().functions()) {
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<double> z(f->numInputs()), w(f->numOutputs());
      for (double& v : z) v = unit(rng);
      for (double& v : w) v = wide(rng);
      for (const MuscleColumns& m : layout.muscles)
        if (m.normTendonForce >= 0 && m.normTendonForce < f->numInputs()) {
          z[m.normTendonForce] = 0.2 + unit(rng);
          z[m.tendonForceDerivative] = wide(rng);
        }
      const int grid = trial % c.data.numGridPoints();
      const PointContext ctx{f->getName() == "initial_activation" ? -1 : grid, c.data.times[grid],
                             false};
      const FunctionCheck check = checkFunction(*f, ctx, z, w);
      EXPECT_TRUE(check.finite) << f->getName();
      EXPECT_LT(check.jacobianError, 1e-6) << f->getName() << ": " << check.describe();
      EXPECT_LT(check.hessianError, 1e-6) << f->getName() << ": " << check.describe();
      EXPECT_EQ(check.undeclaredJacobian, 0) << f->getName();
      EXPECT_EQ(check.undeclaredHessian, 0) << f->getName();
    }
  }
}

class MuscleRedundancySolve : public ::testing::TestWithParam<Scheme> {};

TEST_P(MuscleRedundancySolve, ConvergesAndSatisfiesTheForceBalance) {
  const TranscriptionOptions options = optionsFor(GetParam());
  SyntheticCase c = syntheticCase(options);
  MuscleRedundancyProblem problem(c.muscles, c.actuators, c.data);
  auto transcription = createTranscription(problem.getOcp(), options);
  IpoptOptions ipopt;
  ipopt.tolerance = 1e-6;
  ipopt.constraintTolerance = 1e-8;
  ipopt.progress = false;
  const SolveResult result = solveWithIpopt(
      *transcription, transcription->packTrajectory(problem.calcInitialGuess()), ipopt);
  ASSERT_TRUE(result.success) << result.statusText;
  std::cout << toString(GetParam()) << ": " << result.iterations << " iterations, objective "
            << result.objective << "\n";

  const Eigen::MatrixXd Z = transcription->unpackTrajectory(result.x.data());
  const MuscleLayout& layout = problem.getLayout();
  double worstBalance = 0, worstEquilibrium = 0, reserveMax = 0;
  for (int k = 0; k < c.data.numGridPoints(); ++k) {
    double moment = 0;
    for (int m = 0; m < 3; ++m) {
      const MuscleColumns& col = layout.muscles[m];
      const double lMT = c.data.muscleLengths(k, m), vMT = c.data.muscleSpeeds(k, m);
      double force;
      if (col.normTendonForce >= 0) {
        force = c.muscles[m].calcTendonForce(Z(k, col.normTendonForce));
        // Enforced at every grid point, Hermite–Simpson midpoints included.
        worstEquilibrium = std::max(worstEquilibrium,
                                    std::abs(c.muscles[m].calcEquilibriumResidual(
                                        lMT, vMT, Z(k, col.activation), Z(k, col.normTendonForce),
                                        Z(k, col.tendonForceDerivative))));
      } else {
        force = c.muscles[m].calcRigidTendonOutputs(lMT, vMT, Z(k, col.activation)).tendonForce;
      }
      moment += c.data.momentArms[k](0, m) * force;
    }
    const double reserve = Z(k, layout.actuatorColumns[0]);
    reserveMax = std::max(reserveMax, std::abs(reserve));
    worstBalance = std::max(worstBalance, std::abs(moment + reserve - c.data.netForces(k, 0)));
  }
  std::cout << "worst force balance " << worstBalance << " N·m, worst equilibrium residual "
            << worstEquilibrium << ", largest reserve " << reserveMax << " N·m\n";
  EXPECT_LT(worstBalance, 1e-7);
  EXPECT_LT(worstEquilibrium, 1e-8);
  // The muscles are strong enough: a reserve costs as much as an excitation per unit but
  // produces ~30 times less moment, so it stays small.
  EXPECT_LT(reserveMax, 0.5);
  // Initial activation equals initial excitation.
  for (int m = 0; m < 3; ++m)
    EXPECT_NEAR(Z(0, layout.muscles[m].activation), Z(0, layout.muscles[m].excitation), 1e-8);
}

INSTANTIATE_TEST_SUITE_P(BothTranscriptions, MuscleRedundancySolve,
                         ::testing::Values(Scheme::Trapezoidal, Scheme::HermiteSimpson));

}  // namespace
}  // namespace musco::testing

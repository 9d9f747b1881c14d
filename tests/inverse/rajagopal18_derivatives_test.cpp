// The inverse problem's functions on the rajagopal18 preset (examples/rajagopal18_inverse.toml):
// every function the OCP is built from (multibody force balance, tendon equilibrium, muscle
// dynamics, costs, endpoint links) has its exact Jacobian and Hessian checked against central
// differences (ocp/function_check.hpp) at every grid point, mesh points and Hermite–Simpson
// midpoints alike, of two real operating points: the solved solution and the `bounds` initial guess
// (every activation and excitation 0.5, tendons in equilibrium). The one-hinge toy of
// muscle_redundancy_problem_test.cpp checks random points; here the values are the ones a real
// solve sees (compliant tendons near their slack length, activations at their bounds, 15 reserves).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "../shared/grid_function_checks.hpp"
#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

using Worst = test::WorstChecks;

// Every function at every grid point of trajectory Z (endpoint functions at [z_0 | z_N]).
void checkAll(const InverseCase& c, const Eigen::MatrixXd& Z, const char* which, Worst& worst) {
  test::checkEveryFunctionAtEveryGridPoint(c.problem->getOcp(), *c.transcription, Z, which, worst);
}

TEST(Rajagopal18Derivatives, EveryFunctionAtEveryGridPointOfTheSolutionAndTheGuess) {
  const std::unique_ptr<InverseCase> c = prepareInverse(test::rajagopal18Preset());
  ASSERT_EQ(c->transcription->getScheme(), Scheme::HermiteSimpson);
  const InverseSolution s = solveInverse(*c);
  ASSERT_TRUE(s.result.success) << s.result.statusText;
  Worst worst;
  checkAll(*c, s.trajectory, "solution", worst);
  checkAll(*c, c->problem->calcInitialGuess(), "guess", worst);
  std::printf(
      "%d function checks (%d at midpoints), %zu functions: worst Jacobian error %.2e (%s), "
      "worst Hessian error %.2e (%s)\n",
      worst.checks, worst.midpointChecks, c->problem->getOcp().functions().size(), worst.jacobian,
      worst.jacobianWhere.c_str(), worst.hessian, worst.hessianWhere.c_str());
  EXPECT_GT(worst.midpointChecks, 0);
  // Central differences with δ = 1e-6 are good to about 1e-7 here; the errors are relative
  // (ocp/function_check.hpp).
  EXPECT_LT(worst.jacobian, 1e-6) << worst.jacobianWhere;
  EXPECT_LT(worst.hessian, 1e-6) << worst.hessianWhere;
}

}  // namespace
}  // namespace musco

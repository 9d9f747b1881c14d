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

#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "ocp/function_check.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

struct Worst {
  double jacobian = 0, hessian = 0;
  std::string jacobianWhere, hessianWhere;
  int checks = 0, midpointChecks = 0;
};

// Every function at every grid point of trajectory Z (endpoint functions at [z_0 | z_N]).
void checkAll(const InverseCase& c, const Eigen::MatrixXd& Z, const char* which, Worst& worst) {
  const Transcription& tr = *c.transcription;
  const NlpLayout& layout = tr.getLayout();
  const int G = layout.numGridPoints(), nz = layout.numPointVariables();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> weight(-2, 2);
  for (const OcpFunction* f : c.problem->getOcp().functions()) {
    const bool endpoint = f->numInputs() == 2 * nz;
    ASSERT_TRUE(endpoint || f->numInputs() == nz) << f->getName();
    for (int k = 0; k < (endpoint ? 1 : G); ++k) {
      std::vector<double> z(f->numInputs()), w(f->numOutputs());
      for (int j = 0; j < nz; ++j) {
        z[j] = Z(endpoint ? 0 : k, j);
        if (endpoint) z[nz + j] = Z(G - 1, j);
      }
      for (double& v : w) v = weight(rng);
      const PointContext ctx{endpoint ? -1 : k, tr.gridTimes()[endpoint ? 0 : k],
                             !endpoint && layout.isMidpoint(k)};
      const FunctionCheck check = checkFunction(*f, ctx, z, w);
      const std::string where = std::string(which) + ", " + f->getName() + " at grid " +
                                std::to_string(k) + (ctx.midpoint ? " (midpoint)" : "");
      EXPECT_TRUE(check.finite) << where;
      EXPECT_EQ(check.undeclaredJacobian, 0) << where << ": " << check.describe();
      EXPECT_EQ(check.undeclaredHessian, 0) << where << ": " << check.describe();
      if (check.jacobianError > worst.jacobian) {
        worst.jacobian = check.jacobianError;
        worst.jacobianWhere = where + ": " + check.jacobianWorst;
      }
      if (check.hessianError > worst.hessian) {
        worst.hessian = check.hessianError;
        worst.hessianWhere = where + ": " + check.hessianWorst;
      }
      ++worst.checks;
      worst.midpointChecks += ctx.midpoint;
    }
  }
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

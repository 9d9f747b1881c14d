#pragma once
// Every function of an OCP checked against central differences (ocp/function_check.hpp) at
// every grid point of a trajectory, mesh points and Hermite–Simpson midpoints alike (endpoint
// functions once, at [z_0 | z_N]), with random multiplier weights; the worst errors kept for the
// test to assert. Shared by the derivative tests of the inverse and calibration problems.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "ocp/function_check.hpp"
#include "ocp/ocp_problem.hpp"
#include "transcription/transcription.hpp"

namespace musco::test {

struct WorstChecks {
  double jacobian = 0, hessian = 0;
  std::string jacobianWhere, hessianWhere;
  int checks = 0, midpointChecks = 0;
};

/// `visit` (optional) sees every function checked, with its grid point.
inline void checkEveryFunctionAtEveryGridPoint(
    const OcpProblem& problem, const Transcription& tr, const Eigen::MatrixXd& Z,
    const std::string& which, WorstChecks& worst,
    const std::function<void(const OcpFunction&, int grid)>& visit = {}) {
  const NlpLayout& layout = tr.getLayout();
  const int G = layout.numGridPoints(), nz = layout.numPointVariables();
  ASSERT_EQ(Z.rows(), G);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> weight(-2, 2);
  for (const OcpFunction* f : problem.functions()) {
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
      const std::string where = which + ", " + f->getName() + " at grid " + std::to_string(k) +
                                (ctx.midpoint ? " (midpoint)" : "");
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
      if (visit) visit(*f, ctx.grid);
    }
  }
}

}  // namespace musco::test

// OpenSimIpoptSolver (static_optimization/opensim_ipopt_solver.hpp): OpenSim's optimizer
// (SimTK::Optimizer, InteriorPoint) on min Σ|x|^p, A x = b. Stopped at 1e-4 it lands near, not at,
// the exact optimum of static_optimization/effort_solver.hpp.
#include "static_optimization/opensim_ipopt_solver.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <limits>
#include <thread>
#include <vector>

#include "common/error.hpp"
#include "static_optimization/effort_solver.hpp"

namespace musco {
namespace {

struct Problem {
  Eigen::MatrixXd A;
  Eigen::VectorXd b, lower, upper;
};

// Two coordinates, four muscles in [0.01, 1] and one unbounded reserve.
Problem smallProblem() {
  Problem p;
  p.A.resize(2, 5);
  p.A << 3.0, -2.0, 1.5, 0.5, 1.0,  //
      0.5, 1.0, -2.5, 2.0, 0.0;
  p.b = Eigen::Vector2d(2.0, 0.7);
  p.lower = Eigen::VectorXd::Constant(5, 0.01);
  p.upper = Eigen::VectorXd::Constant(5, 1.0);
  p.lower[4] = -std::numeric_limits<double>::infinity();
  p.upper[4] = std::numeric_limits<double>::infinity();
  return p;
}

TEST(OpenSimIpoptSolver, LandsNearTheExactOptimum) {
  const Problem p = smallProblem();
  for (double exponent : {2.0, 3.0}) {
    OpenSimIpoptOptions options;
    options.exponent = exponent;
    OpenSimIpoptSolver solver(options);
    Eigen::VectorXd x, lambda;
    const OpenSimIpoptStatus status = solver.solve(p.A, p.b, p.lower, p.upper, x, lambda);
    EffortSolverOptions exact;
    exact.exponent = exponent;
    EffortSolverWorkspace ws;
    Eigen::VectorXd xExact, lambdaExact;
    solveEffortProblem(p.A, p.b, p.lower, p.upper, exact, ws, xExact, lambdaExact);
    std::cout << "p = " << exponent << ": " << status.statusText << " after " << status.iterations
              << " iterations, |x − x_exact|∞ " << (x - xExact).lpNorm<Eigen::Infinity>() << "\n";
    EXPECT_TRUE(status.converged);
    EXPECT_GT(status.iterations, 0);
    EXPECT_LT((p.A * x - p.b).lpNorm<Eigen::Infinity>(), 1e-4);
    for (int j = 0; j < 5; ++j) {
      EXPECT_GE(x[j], p.lower[j]);
      EXPECT_LE(x[j], p.upper[j]);
    }
    EXPECT_LT((x - xExact).lpNorm<Eigen::Infinity>(), 1e-2);
    ASSERT_EQ(lambda.size(), 2);  // SimTK::Optimizer reports no multipliers
    EXPECT_TRUE(lambda.array().isNaN().all());
    double objective = 0;
    for (int j = 0; j < 5; ++j) objective += calcEffort(x[j], exponent);
    EXPECT_DOUBLE_EQ(status.objective, objective);
  }
}

TEST(OpenSimIpoptSolver, RepeatedAndConcurrentSolvesGiveTheSameAnswer) {
  const Problem p = smallProblem();
  OpenSimIpoptSolver first;
  Eigen::VectorXd x0, l0;
  first.solve(p.A, p.b, p.lower, p.upper, x0, l0);
  std::vector<Eigen::VectorXd> xs(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      OpenSimIpoptSolver solver;
      Eigen::VectorXd lambda;
      for (int k = 0; k < 3; ++k) solver.solve(p.A, p.b, p.lower, p.upper, xs[t], lambda);
    });
  for (std::thread& t : threads) t.join();
  for (const Eigen::VectorXd& x : xs) EXPECT_EQ(x, x0);  // bit for bit
}

// OpenSim records the last iterate when the optimizer gives up; so do we, inside the bounds.
TEST(OpenSimIpoptSolver, ReportsAnUnconvergedSolveWithItsLastIterate) {
  const Problem p = smallProblem();
  OpenSimIpoptOptions options;
  options.maxIterations = 1;
  OpenSimIpoptSolver solver(options);
  Eigen::VectorXd x, lambda;
  const OpenSimIpoptStatus status = solver.solve(p.A, p.b, p.lower, p.upper, x, lambda);
  std::cout << "max 1 iteration: " << status.statusText << "\n";
  EXPECT_FALSE(status.converged);
  EXPECT_FALSE(status.statusText.empty());
  ASSERT_EQ(x.size(), 5);
  for (int j = 0; j < 4; ++j) {
    EXPECT_GT(x[j], p.lower[j]);
    EXPECT_LT(x[j], p.upper[j]);
  }
  OpenSimIpoptSolver converged;
  Eigen::VectorXd xConverged;
  const double best = converged.solve(p.A, p.b, p.lower, p.upper, xConverged, lambda).objective;
  EXPECT_GT(status.objective, best + 1e-3);  // not the answer yet
}

TEST(OpenSimIpoptSolver, RejectsBadInput) {
  const Problem p = smallProblem();
  OpenSimIpoptSolver solver;
  Eigen::VectorXd x, lambda;
  EXPECT_THROW(solver.solve(p.A, Eigen::VectorXd::Zero(3), p.lower, p.upper, x, lambda), Error);
  Eigen::VectorXd lower = p.lower;
  lower[1] = 2.0;
  EXPECT_THROW(solver.solve(p.A, p.b, lower, p.upper, x, lambda), Error);
  OpenSimIpoptOptions options;
  options.exponent = 1.0;
  EXPECT_THROW(OpenSimIpoptSolver bad(options), Error);
}

}  // namespace
}  // namespace musco

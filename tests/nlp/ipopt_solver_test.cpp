// The Ipopt adapter: status, final iterate on failure, warm start, options, progress output.
#include "nlp/ipopt_solver.hpp"

#include <gtest/gtest.h>

#include "../ocp/test_problems.hpp"
#include "common/error.hpp"

namespace musco::testing {
namespace {

std::unique_ptr<Transcription> transcribe(const OcpProblem& problem, int n = 10) {
  TranscriptionOptions options;
  options.numIntervals = n;
  return createTranscription(problem, options);
}

IpoptOptions quiet() {
  IpoptOptions o;
  o.progress = false;
  o.tolerance = o.constraintTolerance = 1e-9;
  return o;
}

TEST(IpoptSolver, SolvesAndReportsTheBreakdown) {
  const OcpProblem problem = nonlinearProblem();
  auto t = transcribe(problem);
  const SolveResult r = solveWithIpopt(*t, t->initialGuess(), quiet());
  ASSERT_TRUE(r.success) << r.statusText;
  EXPECT_EQ(r.status, SolveStatus::Success);
  EXPECT_EQ(r.statusText, "Solve_Succeeded");
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.solveTime, 0.0);
  ASSERT_EQ(r.objectiveTerms.size(), 2u);
  EXPECT_EQ(r.objectiveTerms[0].first, "effort");
  EXPECT_EQ(r.objectiveTerms[1].first, "nonlinear cost");
  EXPECT_NEAR(r.objectiveTerms[0].second + r.objectiveTerms[1].second, r.objective, 1e-12);
  // The iterate is feasible for the assembled constraints.
  auto ws = t->createWorkspace();
  std::vector<double> g(t->numConstraints()), gl(g.size()), gu(g.size());
  t->calcConstraints(ws, r.x.data(), g.data());
  t->getConstraintBounds(gl.data(), gu.data());
  for (size_t k = 0; k < g.size(); ++k) {
    EXPECT_GE(g[k], gl[k] - 1e-6) << t->getLayout().constraintName(int(k));
    EXPECT_LE(g[k], gu[k] + 1e-6) << t->getLayout().constraintName(int(k));
  }
  EXPECT_EQ(r.lambda.size(), t->numConstraints());

  // Warm start from the solution (primal only, so the barrier starts again): same optimum.
  const SolveResult warm = solveWithIpopt(*t, r.x, quiet());
  ASSERT_TRUE(warm.success);
  EXPECT_LE(warm.iterations, r.iterations);
  EXPECT_NEAR(warm.objective, r.objective, 1e-7);
}

TEST(IpoptSolver, KeepsTheFinalIterateWhenItFails) {
  const OcpProblem problem = nonlinearProblem();
  auto t = transcribe(problem);
  IpoptOptions o = quiet();
  o.maxIterations = 2;
  const Eigen::VectorXd guess = t->initialGuess();
  const SolveResult r = solveWithIpopt(*t, guess, o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, SolveStatus::MaximumIterations);
  EXPECT_EQ(r.statusText, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(r.iterations, 2);
  ASSERT_EQ(r.x.size(), guess.size());
  EXPECT_GT((r.x - guess).norm(), 1e-6);
}

// maxWallTime stops Ipopt from the intermediate callback: a limit passed by the first one stops
// at iteration 0 with the starting point kept; a generous one changes nothing.
TEST(IpoptSolver, StopsAtTheWallClockLimit) {
  const OcpProblem problem = nonlinearProblem();
  auto t = transcribe(problem);
  IpoptOptions o = quiet();
  o.maxWallTime = 1e-9;
  const SolveResult r = solveWithIpopt(*t, t->initialGuess(), o);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, SolveStatus::MaximumTime);
  EXPECT_EQ(r.statusText, "Maximum_WallTime_Exceeded");
  EXPECT_STREQ(toString(r.status), "wall-clock time limit reached");
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.x.size(), t->numVariables());
  o.maxWallTime = 1000;
  const SolveResult full = solveWithIpopt(*t, t->initialGuess(), o);
  const SolveResult unlimited = solveWithIpopt(*t, t->initialGuess(), quiet());
  EXPECT_TRUE(full.success) << full.statusText;
  EXPECT_EQ(full.iterations, unlimited.iterations);
  EXPECT_EQ(full.x, unlimited.x);
}

TEST(IpoptSolver, ReportsInfeasibleProblems) {
  // x(1) = 1 unreachable with |u| <= 1 (at most 1/4).
  const OcpProblem problem = doubleIntegrator(1.0, {-1.0, 1.0});
  auto t = transcribe(problem);
  const SolveResult r = solveWithIpopt(*t, t->initialGuess(), quiet());
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.status, SolveStatus::Infeasible) << r.statusText;
  EXPECT_GT(r.primalInfeasibility, 1e-3);
}

TEST(IpoptSolver, RejectsBadInput) {
  const OcpProblem problem = doubleIntegrator();
  auto t = transcribe(problem);
  auto message = [&](const Eigen::VectorXd& guess, const IpoptOptions& o) -> std::string {
    try {
      solveWithIpopt(*t, guess, o);
    } catch (const Error& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_EQ(message(Eigen::VectorXd::Zero(3), quiet()),
            "Ipopt: initial guess has 3 entries, the NLP has 63 variables");
  IpoptOptions o = quiet();
  o.stringOptions = {{"linear_solver", "ma27"}};
  EXPECT_EQ(message(t->initialGuess(), o),
            "Ipopt: linear_solver 'ma27' is not available, only mumps");
  o.stringOptions = {{"no_such_option", "yes"}};
  EXPECT_EQ(message(t->initialGuess(), o), "Ipopt rejected option 'no_such_option'");
}

TEST(IpoptSolver, ProgressLinesCanBeSilenced) {
  const OcpProblem problem = doubleIntegrator();
  auto t = transcribe(problem, 4);
  IpoptOptions o = quiet();
  o.progress = true;
  ::testing::internal::CaptureStderr();
  ASSERT_TRUE(solveWithIpopt(*t, t->initialGuess(), o).success);
  const std::string loud = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(loud.find("iter    0  objective"), std::string::npos) << loud;
  o.progress = false;
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  ASSERT_TRUE(solveWithIpopt(*t, t->initialGuess(), o).success);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");  // no Ipopt banner either
}

}  // namespace
}  // namespace musco::testing

// The transcription evaluates grid points on several threads (TranscriptionOptions::threads,
// `threads` in a problem file's [solver] table): the hanging mass of hanging_mass_test.cpp,
// solved on 1 and on 2 threads, must give the same iterations and the same solution to the
// last bit, in explicit mode (limited-memory Hessian: the multibody dynamics' and the muscle
// equilibrium's per-thread workspaces) and implicit mode with the exact Hessian (the residual's
// and the second differences' workspaces).
#include <gtest/gtest.h>

#include <cstring>

#include "solve/problem_file.hpp"
#include "solve/solve_case.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::TempDir;

SolveSolution solveOn(int threads, const std::string& mode, const std::string& hessian) {
  TempDir dir;
  const std::string extra =
      "threads = " + std::to_string(threads) + "\nhessian = \"" + hessian + "\"\n";
  std::unique_ptr<SolveCase> c = prepareSolve(readProblemFile(
      dir.write("p.toml", test::hangingMassProblem(mode, "compliant", "hermite-simpson", extra))));
  EXPECT_EQ(c->transcription->numThreads(), threads);
  SolveSolution s = solveCase(*c, false);
  EXPECT_TRUE(s.result.success) << s.result.statusText;
  return s;
}

void expectSameBits(const std::string& mode, const std::string& hessian) {
  const SolveSolution one = solveOn(1, mode, hessian), two = solveOn(2, mode, hessian);
  EXPECT_EQ(one.result.iterations, two.result.iterations);
  ASSERT_EQ(one.result.x.size(), two.result.x.size());
  int differing = 0;
  for (Eigen::Index i = 0; i < one.result.x.size(); ++i)
    differing += std::memcmp(&one.result.x[i], &two.result.x[i], sizeof(double)) != 0;
  EXPECT_EQ(differing, 0) << differing << " of " << one.result.x.size() << " variables differ";
  std::cout << mode << ", " << hessian << " Hessian: " << one.result.iterations << " iterations, "
            << one.seconds << " s on 1 thread, " << two.seconds << " s on 2; t_f "
            << one.times.back() << " s, " << differing << " bits differ\n";
}

TEST(HangingMassThreads, ExplicitLimitedMemoryIsBitIdentical) {
  expectSameBits("explicit", "limited-memory");
}

TEST(HangingMassThreads, ImplicitExactHessianIsBitIdentical) {
  expectSameBits("implicit", "exact");
}

}  // namespace
}  // namespace musco

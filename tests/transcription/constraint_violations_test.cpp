// findConstraintViolations groups the rows an iterate violates by what they are, with the
// worst distance outside the bounds, the number of rows and their time span.
#include "transcription/constraint_violations.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "../ocp/test_problems.hpp"

namespace musco::testing {
namespace {

TEST(ConstraintViolations, GroupsPathRowsAndDefectsWithTheirTimes) {
  // ẏ = ζ, path ζ + y − u = 0; trapezoidal, 4 intervals of 0.25 s.
  OcpProblem problem = implicitFirstOrder(false);
  TranscriptionOptions options;
  options.numIntervals = 4;
  options.scheme = Scheme::Trapezoidal;
  problem.setGridTimes(gridTimes(options, 0.0, 1.0));
  auto t = createTranscription(problem, options);
  // y = 1, u = 0, ζ = 0 except ζ = 0.5 at grid 2: the path row is 1 everywhere (1.5 at grid 2),
  // the defects of intervals 2 and 3 are ∓h/2·0.5 = ∓0.0625; the endpoint y(1) = 0 is a bound.
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(t->getLayout().numGridPoints(), 3);
  Z.col(0).setOnes();
  Z(2, 2) = 0.5;
  const std::vector<ConstraintViolation> v =
      findConstraintViolations(*t, t->packTrajectory(Z), 1e-3, 10);
  for (const ConstraintViolation& c : v)
    std::printf("%s: %.6g at %d rows, %.3f-%.3f s\n", c.what.c_str(), c.worst, c.rows, c.t0, c.t1);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].what, "path 'y residual' row 0");
  EXPECT_DOUBLE_EQ(v[0].worst, 1.5);
  EXPECT_EQ(v[0].rows, 5);
  EXPECT_DOUBLE_EQ(v[0].t0, 0.0);
  EXPECT_DOUBLE_EQ(v[0].t1, 1.0);
  EXPECT_EQ(v[1].what, "trapezoidal defect of state 'y'");
  EXPECT_NEAR(v[1].worst, 0.0625, 1e-15);
  EXPECT_EQ(v[1].rows, 2);
  EXPECT_DOUBLE_EQ(v[1].t0, 0.25);
  EXPECT_DOUBLE_EQ(v[1].t1, 0.75);
  // Above every violation: nothing; a cap on the groups keeps the worst.
  EXPECT_TRUE(findConstraintViolations(*t, t->packTrajectory(Z), 2.0, 10).empty());
  const auto worst = findConstraintViolations(*t, t->packTrajectory(Z), 1e-3, 1);
  ASSERT_EQ(worst.size(), 1u);
  EXPECT_EQ(worst[0].what, "path 'y residual' row 0");
}

}  // namespace
}  // namespace musco::testing

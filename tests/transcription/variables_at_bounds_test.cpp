// findVariablesAtBounds: a variable within ε of its bound range counts as at that bound, one
// group per variable and side with its grid points and time span; fixed values (the double
// integrator's endpoint states) and infinite bounds never count.
#include "transcription/variables_at_bounds.hpp"

#include <gtest/gtest.h>

#include "../ocp/test_problems.hpp"

namespace musco::testing {
namespace {

TEST(VariablesAtBounds, GroupsByVariableAndSideWithTheirTimes) {
  // ẍ = u, x: 0 → 1, v: 0 → 0 (fixed endpoints, free inside), u in [−1, 1]; 4 intervals.
  OcpProblem problem = doubleIntegrator(1.0, Bounds{-1, 1});
  TranscriptionOptions options;
  options.numIntervals = 4;
  options.scheme = Scheme::Trapezoidal;
  problem.setGridTimes(gridTimes(options, 0.0, 1.0));
  auto t = createTranscription(problem, options);
  const int G = t->getLayout().numGridPoints();
  ASSERT_EQ(G, 5);
  // x at its fixed values at the ends, u = 1, 1, 1 − 1e-4, 0.5, −1: within 1e-3 of the range 2
  // at grids 0–2 (upper) and 4 (lower); 0.5 is not at a bound.
  Eigen::MatrixXd Z = Eigen::MatrixXd::Zero(G, 3);
  Z(G - 1, 0) = 1;
  Z.col(2) << 1, 1, 1 - 1e-4, 0.5, -1;
  const std::vector<VariableAtBound> v = findVariablesAtBounds(*t, t->packTrajectory(Z), 1e-3, 10);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].what, "control 'u'");
  EXPECT_TRUE(v[0].upper);
  EXPECT_EQ(v[0].bound, 1.0);
  EXPECT_EQ(v[0].points, 3);
  EXPECT_EQ(v[0].gridPoints, 5);
  EXPECT_DOUBLE_EQ(v[0].t0, 0.0);
  EXPECT_DOUBLE_EQ(v[0].t1, 0.5);
  EXPECT_EQ(v[1].what, "control 'u'");
  EXPECT_FALSE(v[1].upper);
  EXPECT_EQ(v[1].bound, -1.0);
  EXPECT_EQ(v[1].points, 1);
  EXPECT_DOUBLE_EQ(v[1].t0, 1.0);
  // A tighter ε leaves 1 − 1e-4 out; a cap keeps the group with the most points.
  EXPECT_EQ(findVariablesAtBounds(*t, t->packTrajectory(Z), 1e-5, 10)[0].points, 2);
  ASSERT_EQ(findVariablesAtBounds(*t, t->packTrajectory(Z), 1e-3, 1).size(), 1u);
  EXPECT_TRUE(findVariablesAtBounds(*t, t->packTrajectory(Z), 1e-3, 1)[0].upper);
}

}  // namespace
}  // namespace musco::testing

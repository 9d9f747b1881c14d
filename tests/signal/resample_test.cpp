#include "signal/resample.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

using namespace musco;

namespace {
const std::vector<double> kNonUniform{0, 0.1, 0.15, 0.3, 0.4, 0.45, 0.6, 0.7};
double quadratic(double t) { return 1 + 2 * t - 3 * t * t; }
}  // namespace

TEST(Resample, MinimumStepAndRule) {
  EXPECT_DOUBLE_EQ(minTimeStep(kNonUniform), 0.05);
  EXPECT_TRUE(needsResampling(kNonUniform));
  std::vector<double> uniform;
  for (int i = 0; i < 200; ++i) uniform.push_back(i * 0.01);  // round-off only
  EXPECT_FALSE(needsResampling(uniform));
}

TEST(Resample, GridByRepeatedAddition) {
  const std::vector<double> grid = uniformGrid(0.0, 1.0, 0.1);
  ASSERT_FALSE(grid.empty());
  EXPECT_EQ(grid.front(), 0.0);
  for (size_t j = 1; j < grid.size(); ++j) EXPECT_EQ(grid[j], grid[j - 1] + 0.1) << j;
  EXPECT_LE(grid.back(), 1.0);
  EXPECT_GT(grid.back() + 0.1, 1.0);
  // 0.1 added ten times is 0.9999999999999999 <= 1, so the grid has 11 points ending below 1;
  // t0 + j·T would have given exactly 1.0.
  EXPECT_EQ(grid.size(), 11u);
  EXPECT_LT(grid.back(), 1.0);
}

TEST(Resample, NonUniformGridReproducesQuadratic) {
  Eigen::MatrixXd data(kNonUniform.size(), 2);
  for (size_t i = 0; i < kNonUniform.size(); ++i) {
    data(i, 0) = quadratic(kNonUniform[i]);
    data(i, 1) = 4 - kNonUniform[i];
  }
  const double T = minTimeStep(kNonUniform);
  const ResampledSignal r = resampleUniform(kNonUniform, data, T);
  ASSERT_EQ(r.data.rows(), static_cast<long>(r.time.size()));
  EXPECT_EQ(r.time, uniformGrid(0.0, 0.7, T));
  EXPECT_GE(r.time.size(), 14u);
  double worst = 0;
  for (size_t j = 0; j < r.time.size(); ++j) {
    worst = std::max(worst, std::fabs(r.data(j, 0) - quadratic(r.time[j])));
    worst = std::max(worst, std::fabs(r.data(j, 1) - (4 - r.time[j])));
  }
  std::printf("resampled quadratic and line: worst error %.3e on %zu points\n", worst,
              r.time.size());
  EXPECT_LT(worst, 1e-12);
}

TEST(Resample, Errors) {
  Eigen::MatrixXd data = Eigen::MatrixXd::Zero(5, 1);
  try {
    resampleUniform({0, 1, 2, 3, 4, 5}, data, 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "resampling: 6 times but 5 rows of data");
  }
  try {
    resampleUniform({0, 1, 2, 3, 4}, data, 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "resampling: a degree-5 spline needs at least 6 samples, got 5");
  }
  EXPECT_THROW(uniformGrid(0, 1, 0), InputError);
}

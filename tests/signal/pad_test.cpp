#include "signal/pad.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

using namespace musco;

TEST(Pad, PointReflectionByHand) {
  // prefix: 2·1 − x[2] = −2, 2·1 − x[1] = 0; suffix: 2·11 − x[3] = 15, 2·11 − x[2] = 18.
  const std::vector<double> x{1, 2, 4, 7, 11};
  const std::vector<double> expected{-2, 0, 1, 2, 4, 7, 11, 15, 18};
  EXPECT_EQ(padReflect(x, 2), expected);
}

TEST(Pad, UniformTimeStaysUniform) {
  const std::vector<double> t{0.0, 0.5, 1.0, 1.5};
  const std::vector<double> expected{-1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5};
  EXPECT_EQ(padReflect(t, 2), expected);
}

TEST(Pad, RowsMatchColumnwisePadding) {
  Eigen::MatrixXd data(5, 2);
  data << 1, 10, 2, 20, 4, 30, 7, 50, 11, 80;
  const Eigen::MatrixXd padded = padReflectRows(data, 2);
  ASSERT_EQ(padded.rows(), 9);
  for (int j = 0; j < 2; ++j) {
    std::vector<double> column(data.col(j).data(), data.col(j).data() + 5);
    const std::vector<double> p = padReflect(column, 2);
    for (int i = 0; i < 9; ++i) EXPECT_EQ(padded(i, j), p[i]) << "row " << i << " col " << j;
  }
}

TEST(Pad, ZeroPadIsIdentity) {
  const std::vector<double> x{3, 1, 4};
  EXPECT_EQ(padReflect(x, 0), x);
}

TEST(Pad, RejectsTooLargePad) {
  try {
    padReflect({1, 2, 3}, 3);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "padding: cannot pad 3 samples by 3 at each end (expected 0 <= pad <= 2)");
  }
}

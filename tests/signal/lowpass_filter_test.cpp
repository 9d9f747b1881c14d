#include "signal/lowpass_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

using namespace musco;

namespace {

std::vector<double> uniformTimes(int n, double T) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = i * T;
  return t;
}

}  // namespace

TEST(LowpassOpenSim, PadsFirstAndKeepsPaddedRows) {
  const int n = 101;
  const std::vector<double> t = uniformTimes(n, 0.01);
  Eigen::MatrixXd data(n, 2);
  for (int i = 0; i < n; ++i) {
    data(i, 0) = std::sin(3 * t[i]) + 0.1 * std::cos(40 * t[i]);
    data(i, 1) = t[i] * t[i];
  }
  const FilteredSignal f = lowpassOpenSim(t, data, 6.0);
  EXPECT_EQ(f.padRows, 50);
  EXPECT_FALSE(f.resampled);
  // Padding is 2·t_0 − t_k: round-off makes the padded steps differ from 0.01 by ~2e-16, just
  // under OpenSim's resampling threshold (2.2e-16) here.
  EXPECT_EQ(f.step, minTimeStep(padReflect(t, 50)));
  EXPECT_NEAR(f.step, 0.01, 1e-15);
  ASSERT_EQ(f.time.size(), 201u);
  ASSERT_EQ(f.data.rows(), 201);
  EXPECT_EQ(f.time, padReflect(t, 50));
  EXPECT_NEAR(f.time.front(), -0.5, 1e-15);
  EXPECT_NEAR(f.time.back(), 1.5, 1e-15);
  // Same as padding, then Signal::LowpassIIR on each padded column.
  const Eigen::MatrixXd padded = padReflectRows(data, 50);
  for (int j = 0; j < 2; ++j) {
    const std::vector<double> column(padded.col(j).data(), padded.col(j).data() + 201);
    const std::vector<double> expected = lowpassIIR(f.step, 6.0, column);
    for (int i = 0; i < 201; ++i) ASSERT_EQ(f.data(i, j), expected[i]) << i << "," << j;
  }
}

TEST(LowpassOpenSim, SineAtCutoffHalvedInTheMiddle) {
  const double T = 0.01, fc = 6.0;
  const int n = 1501;
  const std::vector<double> t = uniformTimes(n, T);
  Eigen::MatrixXd data(n, 1);
  for (int i = 0; i < n; ++i) data(i, 0) = std::sin(2 * M_PI * fc * t[i]);
  const FilteredSignal f = lowpassOpenSim(t, data, fc);
  // Middle 5 s (30 periods) of the original record: rows P + 500 … P + 1000.
  double s = 0, c = 0;
  const int i0 = f.padRows + 500, i1 = f.padRows + 1000;
  for (int i = i0; i < i1; ++i) {
    s += f.data(i, 0) * std::sin(2 * M_PI * fc * f.time[i]);
    c += f.data(i, 0) * std::cos(2 * M_PI * fc * f.time[i]);
  }
  const double amplitude = 2 * s / (i1 - i0), quadrature = 2 * c / (i1 - i0);
  std::printf("lowpassOpenSim, sine at fc: amplitude %.9f (expected 0.5), quadrature %.2e\n",
              amplitude, quadrature);
  EXPECT_NEAR(amplitude, 0.5, 1e-6);
  EXPECT_NEAR(quadrature, 0.0, 1e-6);
}

TEST(LowpassOpenSim, ResamplesNonUniformPaddedGrid) {
  // 100 Hz with one short step of 5 ms between rows 99 and 100.
  const int n = 200;
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(0.01 * i - (i >= 100 ? 0.005 : 0.0));
  Eigen::MatrixXd data(n, 1);
  for (int i = 0; i < n; ++i) data(i, 0) = 2.0 - t[i];
  const FilteredSignal f = lowpassOpenSim(t, data, 6.0);
  EXPECT_TRUE(f.resampled);
  EXPECT_EQ(f.padRows, 100);
  const std::vector<double> padded = padReflect(t, 100);
  EXPECT_NEAR(f.step, 0.005, 1e-15);
  EXPECT_EQ(f.time, uniformGrid(padded.front(), padded.back(), f.step));
  ASSERT_EQ(f.data.rows(), static_cast<long>(f.time.size()));
  // A straight line survives padding (point reflection keeps it a line), the spline and the
  // filter's unit DC gain, except for the filter's start-up on a ramp: check the middle only.
  const size_t mid = f.time.size() / 2;
  std::printf("resampled ramp: %zu rows, value %.12f at t = %.6f\n", f.time.size(), f.data(mid, 0),
              f.time[mid]);
  EXPECT_NEAR(f.data(mid, 0), 2.0 - f.time[mid], 1e-6);
}

TEST(LowpassOpenSim, Errors) {
  const Eigen::MatrixXd three = Eigen::MatrixXd::Zero(3, 1);
  try {
    lowpassOpenSim({0, 1, 2}, three, 6);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "low-pass filter: needs at least 4 rows, got 3");
  }
  const Eigen::MatrixXd four = Eigen::MatrixXd::Zero(4, 1);
  try {
    lowpassOpenSim({0, 1, 2, 3}, four, -1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "low-pass filter: cut-off frequency must be positive, got -1 Hz");
  }
  try {
    lowpassOpenSim({0, 1, 1, 3}, four, 6);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "low-pass filter: times must be strictly increasing, but row 2 has 1 after 1");
  }
  try {
    lowpassOpenSim({0, 1, 2, 3, 4}, four, 6);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "low-pass filter: 5 times but 4 rows of data");
  }
}

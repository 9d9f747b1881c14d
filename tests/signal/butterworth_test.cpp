#include "signal/butterworth.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"

using namespace musco;

namespace {

// Amplitude and quadrature part of y at frequency f over samples [i0, i1), by projection on
// sin and cos (exact for a pure sine over whole periods).
std::pair<double, double> projectSine(const std::vector<double>& y, double T, double f, int i0,
                                      int i1) {
  double s = 0, c = 0;
  for (int i = i0; i < i1; ++i) {
    s += y[i] * std::sin(2 * M_PI * f * i * T);
    c += y[i] * std::cos(2 * M_PI * f * i * T);
  }
  return {2 * s / (i1 - i0), 2 * c / (i1 - i0)};
}

// Magnitude of the digital 3rd-order Butterworth made by the pre-warped bilinear transform.
double butterworthGain(double f, double fc, double T) {
  const double r = std::tan(M_PI * f * T) / std::tan(M_PI * fc * T);
  return 1.0 / std::sqrt(1.0 + std::pow(r, 6));
}

}  // namespace

TEST(Butterworth, CoefficientsByHandAtOmegaOne) {
  // π·fc·T = π/4 gives ω = 1, D = 6: B = [1,3,3,1]/6, A = [1, 0, 1/3, 0].
  const ButterworthCoefficients k = butterworthLowpass3(0.01, 25.0);
  const double expectedB[4] = {1.0 / 6, 0.5, 0.5, 1.0 / 6};
  const double expectedA[4] = {1.0, 0.0, 1.0 / 3, 0.0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(k.b[i], expectedB[i], 1e-15) << i;
    EXPECT_NEAR(k.a[i], expectedA[i], 1e-15) << i;
  }
  EXPECT_EQ(k.cutoffHz, 25.0);
}

TEST(Butterworth, CutoffAboveNyquistIsClamped) {
  EXPECT_DOUBLE_EQ(butterworthLowpass3(0.01, 50.0).cutoffHz, 49.0);
  EXPECT_DOUBLE_EQ(butterworthLowpass3(0.01, 80.0).cutoffHz, 49.0);
  EXPECT_EQ(butterworthLowpass3(0.01, 49.5).cutoffHz, 49.5);
}

TEST(Butterworth, PassCopiesFirstThreeSamples) {
  const ButterworthCoefficients k = butterworthLowpass3(0.01, 6.0);
  const std::vector<double> x{3, -1, 4, 1, 5, 9, 2, 6};
  std::vector<double> y(x.size());
  iirPass(k, x.data(), static_cast<int>(x.size()), y.data());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(y[i], x[i]);
  const double y3 = k.b[0] * x[3] + k.b[1] * x[2] + k.b[2] * x[1] + k.b[3] * x[0] -
                    (k.a[1] * y[2] + k.a[2] * y[1] + k.a[3] * y[0]);
  EXPECT_EQ(y[3], y3);
}

TEST(Butterworth, DcPassesUnchanged) {
  const std::vector<double> x(500, 1.75);
  const std::vector<double> y = lowpassIIR(0.01, 6.0, x);
  double worst = 0;
  for (double v : y) worst = std::max(worst, std::fabs(v - 1.75));
  std::printf("DC through the 6 Hz filter: worst deviation %.3e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

TEST(Butterworth, SineAtCutoffLeavesWithHalfAmplitude) {
  // The forward–backward pass squares |H(fc)| = 1/√2; zero phase means no cosine part.
  const double T = 0.01, fc = 6.0;
  const int n = 3000;  // 30 s; the middle 10 s (60 whole periods) are free of start transients
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::sin(2 * M_PI * fc * i * T);
  const std::vector<double> y = lowpassIIR(T, fc, x);
  const auto [amplitude, quadrature] = projectSine(y, T, fc, 1000, 2000);
  std::printf("sine at fc = 6 Hz: amplitude %.9f (expected 0.5), quadrature %.2e\n", amplitude,
              quadrature);
  EXPECT_NEAR(amplitude, 0.5, 1e-6);
  EXPECT_NEAR(quadrature, 0.0, 1e-6);
}

TEST(Butterworth, GainIsSquaredButterworthMagnitude) {
  const double T = 0.01, fc = 6.0;
  const int n = 3000;
  for (double f : {1.0, 3.0, 12.0, 20.0}) {
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = std::sin(2 * M_PI * f * i * T);
    const std::vector<double> y = lowpassIIR(T, fc, x);
    const double expected = std::pow(butterworthGain(f, fc, T), 2);
    const double amplitude = projectSine(y, T, f, 1000, 2000).first;
    std::printf("f = %4.1f Hz: gain %.9f, expected %.9f\n", f, amplitude, expected);
    EXPECT_NEAR(amplitude, expected, 1e-6) << f;
  }
}

TEST(Butterworth, Errors) {
  try {
    lowpassIIR(0.01, 6.0, {1, 2, 3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "low-pass filter: needs at least 4 samples, got 3");
  }
  try {
    butterworthLowpass3(0.01, 0.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "low-pass filter: cut-off frequency must be positive, got 0 Hz");
  }
  try {
    butterworthLowpass3(0.0, 6.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "low-pass filter: sampling step must be positive, got 0");
  }
}

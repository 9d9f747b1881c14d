#include "signal/butterworth.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace musco {

ButterworthCoefficients butterworthLowpass3(double T, double fc) {
  if (!(T > 0.0))
    throw InputError(fmt::format("low-pass filter: sampling step must be positive, got {}", T));
  if (!(fc > 0.0))
    throw InputError(
        fmt::format("low-pass filter: cut-off frequency must be positive, got {} Hz", fc));
  const double fs = 1.0 / T;
  if (fc >= 0.5 * fs) fc = 0.49 * fs;
  const double w = std::tan(M_PI * fc * T);
  const double w2 = w * w, w3 = w2 * w;
  const double D = (w + 1.0) * (w2 + w + 1.0);
  ButterworthCoefficients k;
  k.cutoffHz = fc;
  const double b0 = w3 / D;
  k.b = {b0, 3.0 * b0, 3.0 * b0, b0};
  k.a = {1.0, (3.0 * w3 + 2.0 * w2 - 2.0 * w - 3.0) / D, (3.0 * w3 - 2.0 * w2 - 2.0 * w + 3.0) / D,
         (w - 1.0) * (w2 - w + 1.0) / D};
  return k;
}

void iirPass(const ButterworthCoefficients& k, const double* x, int n, double* y) {
  for (int i = 0; i < std::min(n, 3); ++i) y[i] = x[i];
  for (int i = 3; i < n; ++i)
    y[i] = k.b[0] * x[i] + k.b[1] * x[i - 1] + k.b[2] * x[i - 2] + k.b[3] * x[i - 3] -
           (k.a[1] * y[i - 1] + k.a[2] * y[i - 2] + k.a[3] * y[i - 3]);
}

void iirForwardBackward(const ButterworthCoefficients& k, const double* x, int n, double* y,
                        double* work) {
  iirPass(k, x, n, work);
  std::reverse(work, work + n);
  iirPass(k, work, n, y);
  std::reverse(y, y + n);
}

std::vector<double> lowpassIIR(double T, double fc, const std::vector<double>& x) {
  const int n = static_cast<int>(x.size());
  if (n < 4) throw InputError(fmt::format("low-pass filter: needs at least 4 samples, got {}", n));
  const ButterworthCoefficients k = butterworthLowpass3(T, fc);
  std::vector<double> y(n), r(n);
  iirForwardBackward(k, x.data(), n, y.data(), r.data());
  return y;
}

}  // namespace musco

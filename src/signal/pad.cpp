#include "signal/pad.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {
namespace {

void checkPad(long n, int P) {
  if (P < 0 || P > n - 1)
    throw InputError(fmt::format(
        "padding: cannot pad {} samples by {} at each end (expected 0 <= pad <= {})", n, P, n - 1));
}

}  // namespace

std::vector<double> padReflect(const std::vector<double>& x, int P) {
  const int n = static_cast<int>(x.size());
  checkPad(n, P);
  std::vector<double> out(n + 2 * P);
  for (int i = 0; i < P; ++i) out[i] = 2.0 * x[0] - x[P - i];
  for (int i = 0; i < n; ++i) out[P + i] = x[i];
  for (int k = 0; k < P; ++k) out[P + n + k] = 2.0 * x[n - 1] - x[n - 2 - k];
  return out;
}

Eigen::MatrixXd padReflectRows(const Eigen::MatrixXd& data, int P) {
  const long n = data.rows();
  checkPad(n, P);
  Eigen::MatrixXd out(n + 2 * P, data.cols());
  for (int i = 0; i < P; ++i) out.row(i) = 2.0 * data.row(0) - data.row(P - i);
  out.middleRows(P, n) = data;
  for (int k = 0; k < P; ++k) out.row(P + n + k) = 2.0 * data.row(n - 1) - data.row(n - 2 - k);
  return out;
}

}  // namespace musco

#include "signal/spline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "signal/gcvspl.hpp"

namespace musco {
namespace {

constexpr int kMaxHalfOrder = 4;

int halfOrderOf(int degree) { return std::clamp((degree + 1) / 2, 1, kMaxHalfOrder); }

void checkKnots(const std::vector<double>& t, int halfOrder, const std::string& what) {
  const int n = static_cast<int>(t.size());
  if (n < 2 * halfOrder)
    throw InputError(fmt::format("{}: a degree-{} spline needs at least {} samples, got {}", what,
                                 2 * halfOrder - 1, 2 * halfOrder, n));
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]))
      throw InputError(fmt::format("{}: time at row {} is not finite", what, i));
    if (i > 0 && !(t[i] > t[i - 1]))
      throw InputError(
          fmt::format("{}: times must be strictly increasing, but row {} has {} after {}", what, i,
                      t[i], t[i - 1]));
  }
}

// SPLDER's initial search hint, as GCVSPLUtil::splder computes it.
int intervalHint(const std::vector<double>& t, double x) {
  const int n = static_cast<int>(t.size());
  const double h = std::ceil(n * (x - t[0]) / (t[n - 1] - t[0]));
  return std::isfinite(h) ? static_cast<int>(std::clamp(h, 0.0, double(n))) : 1;
}

}  // namespace

int interpolatingDegree(int requested, int n) {
  int d = std::min(requested, n - 1);
  if (d % 2 == 0) --d;
  return std::max(d, 1);
}

GcvSpline::GcvSpline(int degree, std::vector<double> t, const std::vector<double>& y,
                     const std::string& what, GcvFit fit)
    : halfOrder_(halfOrderOf(degree)), t_(std::move(t)) {
  if (y.size() != t_.size())
    throw InputError(fmt::format("{}: {} times but {} values", what, t_.size(), y.size()));
  checkKnots(t_, halfOrder_, what);
  for (size_t i = 0; i < y.size(); ++i)
    if (!std::isfinite(y[i]))
      throw InputError(fmt::format("{}: value at row {} is not finite", what, i));
  c_.resize(t_.size());
  const int ier =
      fit == GcvFit::Interpolate
          ? internal::gcvsplInterpolate(halfOrder_, numKnots(), t_.data(), 1, y.data(), c_.data(),
                                        1)
          : internal::gcvsplFit(halfOrder_, numKnots(), t_.data(), y.data(), c_.data(), 1);
  if (ier != 0) throw Error(fmt::format("{}: GCVSPL failed with error code {}", what, ier));
}

double GcvSpline::calcDerivative(int order, double t) const {
  MUSCO_ASSERT(halfOrder_ > 0 && order >= 0);
  double work[2 * kMaxHalfOrder];
  int interval = intervalHint(t_, t);
  return internal::gcvsplEval(order, halfOrder_, numKnots(), t, t_.data(), c_.data(), 1, interval,
                              work);
}

SplineSet::SplineSet(int degree, std::vector<double> t, const Eigen::MatrixXd& data,
                     const std::string& what, GcvFit fit)
    : halfOrder_(halfOrderOf(degree)),
      numColumns_(static_cast<int>(data.cols())),
      t_(std::move(t)) {
  const int n = numKnots();
  if (data.rows() != n)
    throw InputError(fmt::format("{}: {} times but {} rows of data", what, n, data.rows()));
  checkKnots(t_, halfOrder_, what);
  c_.resize(static_cast<size_t>(n) * numColumns_);
  for (int j = 0; j < numColumns_; ++j)
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(data(i, j)))
        throw InputError(fmt::format("{}: value at row {}, column {} is not finite", what, i, j));
  if (numColumns_ == 0) return;
  if (fit == GcvFit::Interpolate) {
    // Eigen's default storage is column-major: column j starts at data.data() + j·n.
    const int ier = internal::gcvsplInterpolate(halfOrder_, n, t_.data(), numColumns_, data.data(),
                                                c_.data(), numColumns_);
    if (ier != 0) throw Error(fmt::format("{}: GCVSPL failed with error code {}", what, ier));
    return;
  }
  for (int j = 0; j < numColumns_; ++j) {
    const int ier = internal::gcvsplFit(halfOrder_, n, t_.data(), data.col(j).data(), c_.data() + j,
                                        numColumns_);
    if (ier != 0)
      throw Error(fmt::format("{}: GCVSPL failed on column {} with error code {}", what, j, ier));
  }
}

double SplineSet::calcDerivative(int order, int column, double t) const {
  MUSCO_ASSERT(column >= 0 && column < numColumns_ && order >= 0);
  double work[2 * kMaxHalfOrder];
  int interval = intervalHint(t_, t);
  return internal::gcvsplEval(order, halfOrder_, numKnots(), t, t_.data(), c_.data() + column,
                              numColumns_, interval, work);
}

void SplineSet::calcDerivatives(int order, double t, Eigen::Ref<Eigen::VectorXd> out) const {
  MUSCO_ASSERT(out.size() == numColumns_ && order >= 0);
  double work[2 * kMaxHalfOrder];
  int interval = intervalHint(t_, t);
  for (int j = 0; j < numColumns_; ++j)
    out[j] = internal::gcvsplEval(order, halfOrder_, numKnots(), t, t_.data(), c_.data() + j,
                                  numColumns_, interval, work);
}

void SplineSet::calc(double t, Eigen::Ref<Eigen::VectorXd> value, Eigen::Ref<Eigen::VectorXd> d1,
                     Eigen::Ref<Eigen::VectorXd> d2) const {
  calcDerivatives(0, t, value);
  calcDerivatives(1, t, d1);
  calcDerivatives(2, t, d2);
}

}  // namespace musco

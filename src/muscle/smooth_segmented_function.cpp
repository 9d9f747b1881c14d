#include "muscle/smooth_segmented_function.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace musco {

namespace {
constexpr double kTol = 100.0 * std::numeric_limits<double>::epsilon();
constexpr int kMaxIterations = 60;
}  // namespace

SmoothSegmentedFunction::SmoothSegmentedFunction(std::string name,
                                                 std::vector<QuinticBezierSegment> segments,
                                                 double kMin, double kMax)
    : name_(std::move(name)), segments_(std::move(segments)), kMin_(kMin), kMax_(kMax) {
  if (segments_.empty()) throw Error(fmt::format("{}: a curve needs at least one segment", name_));
  xSamples_.resize(segments_.size());
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const QuinticBezierSegment& s = segments_[i];
    if (i > 0 && s.x[0] != segments_[i - 1].x[5])
      throw Error(
          fmt::format("{}: segment {} does not start where segment {} ends", name_, i, i - 1));
    for (int j = 0; j < kGuessSamples; ++j) {
      xSamples_[i][j] = calcBezierValue(double(j) / (kGuessSamples - 1), s.x);
      if (j > 0 && !(xSamples_[i][j] > xSamples_[i][j - 1]))
        throw Error(fmt::format("{}: segment {} is not increasing in x", name_, i));
    }
  }
  xMin_ = segments_.front().x[0];
  yMin_ = segments_.front().y[0];
  xMax_ = segments_.back().x[5];
  yMax_ = segments_.back().y[5];
}

int SmoothSegmentedFunction::findSegment(double x) const {
  if (!(x >= xMin_ && x <= xMax_)) return -1;
  const int n = int(segments_.size());
  for (int i = 0; i < n; ++i)
    if (x >= segments_[i].x[0] && x < segments_[i].x[5]) return i;
  return n - 1;  // x == x_max
}

double SmoothSegmentedFunction::calcU(int segment, double x) const {
  const QuinticBezierSegment& s = segments_[segment];
  const std::array<double, kGuessSamples>& xs = xSamples_[segment];
  int j = 0;
  while (j < kGuessSamples - 2 && x >= xs[j + 1]) ++j;
  const double h = 1.0 / (kGuessSamples - 1);
  double lo = j * h, hi = (j + 1) * h;
  double u = lo + h * std::min(1.0, std::max(0.0, (x - xs[j]) / (xs[j + 1] - xs[j])));
  double r = calcBezierValue(u, s.x) - x;
  for (int it = 0; std::abs(r) > kTol && it < kMaxIterations; ++it) {
    (r > 0.0 ? hi : lo) = u;
    const double next = u - r / calcBezierDerivativeU(u, s.x, 1);
    u = (next >= lo && next <= hi) ? next : 0.5 * (lo + hi);  // also catches x′ = 0 (NaN/inf)
    r = calcBezierValue(u, s.x) - x;
  }
  if (std::abs(r) > kTol)
    throw Error(fmt::format("{}: could not solve x(u) = {} on segment {} (residual {})", name_, x,
                            segment, r));
  return u;
}

CurvePoint SmoothSegmentedFunction::calcValueAndDerivatives(double x) const {
  if (std::isnan(x)) return {x, x, x};
  if (x < xMin_) return {yMin_ + kMin_ * (x - xMin_), kMin_, 0.0};
  if (x > xMax_) return {yMax_ + kMax_ * (x - xMax_), kMax_, 0.0};
  const int i = findSegment(x);
  const QuinticBezierSegment& s = segments_[i];
  const double u = calcU(i, x);
  const double x1 = calcBezierDerivativeU(u, s.x, 1), x2 = calcBezierDerivativeU(u, s.x, 2);
  const double y1 = calcBezierDerivativeU(u, s.y, 1), y2 = calcBezierDerivativeU(u, s.y, 2);
  return {calcBezierValue(u, s.y), y1 / x1, (y2 / x1 - y1 * x2 / (x1 * x1)) / x1};
}

double SmoothSegmentedFunction::calcValue(double x) const {
  if (std::isnan(x)) return x;
  if (x < xMin_) return yMin_ + kMin_ * (x - xMin_);
  if (x > xMax_) return yMax_ + kMax_ * (x - xMax_);
  const int i = findSegment(x);
  return calcBezierValue(calcU(i, x), segments_[i].y);
}

double SmoothSegmentedFunction::calcDerivative(double x, int order) const {
  switch (order) {
    case 0:
      return calcValue(x);
    case 1:
      return calcValueAndDerivatives(x).slope;
    case 2:
      return calcValueAndDerivatives(x).curvature;
    default:
      throw Error(fmt::format("{}: derivative order {} not supported (0, 1 or 2)", name_, order));
  }
}

}  // namespace musco

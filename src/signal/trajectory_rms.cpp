#include "signal/trajectory_rms.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "signal/spline.hpp"

namespace musco {

namespace {

SplineSet splineColumns(const SampledTrajectory& t) {
  const int n = static_cast<int>(t.time.size());
  if (n < 2) throw InputError(t.what, 0, "a trajectory needs at least 2 samples to be compared");
  if (t.values.rows() != n)
    throw InputError(t.what, 0, "a trajectory needs one row of values per time");
  return SplineSet(interpolatingDegree(5, n), t.time, t.values, t.what);
}

}  // namespace

double calcMocoTrajectoryRms(const SampledTrajectory& a, const SampledTrajectory& b) {
  if (a.values.cols() != b.values.cols())
    throw InputError(b.what, 0, "the two trajectories have different numbers of columns");
  const Eigen::Index C = a.values.cols();
  if (C == 0) return 0.0;
  const SplineSet sa = splineColumns(a), sb = splineColumns(b);
  const double t0 = std::min(a.time.front(), b.time.front());
  const double t1 = std::max(a.time.back(), b.time.back());
  const int n = static_cast<int>(std::max(a.time.size(), b.time.size()));
  const double h = (t1 - t0) / (n - 1);
  const double slack = kTimeRangeSlack * (t1 - t0);
  auto evaluate = [slack](const SplineSet& s, const SampledTrajectory& tr, double t,
                          Eigen::VectorXd& y) {
    if (tr.time.front() - slack <= t && t <= tr.time.back() + slack)
      s.calcDerivatives(0, std::clamp(t, tr.time.front(), tr.time.back()), y);
    else
      y.setZero();
  };
  Eigen::VectorXd ya(C), yb(C);
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = i == n - 1 ? t1 : t0 + i * h;  // the last time exactly, never past it
    evaluate(sa, a, t, ya);
    evaluate(sb, b, t, yb);
    integral += (i == 0 || i == n - 1 ? 0.5 : 1.0) * h * (ya - yb).squaredNorm();
  }
  return std::sqrt(integral / (t1 - t0) / static_cast<double>(C));
}

}  // namespace musco

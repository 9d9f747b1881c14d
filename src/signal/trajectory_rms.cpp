#include "signal/trajectory_rms.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "signal/spline.hpp"

namespace musco {

namespace {

SplineSet splineColumns(const Table& t, const std::vector<std::string>& labels) {
  if (t.numRows() < 2)
    throw InputError(t.sourceFile, 0, "a trajectory needs at least 2 rows to be compared");
  Eigen::MatrixXd data(t.numRows(), static_cast<Eigen::Index>(labels.size()));
  for (size_t c = 0; c < labels.size(); ++c) data.col(c) = t.column(labels[c]);
  const int degree = interpolatingDegree(5, static_cast<int>(t.numRows()));
  return SplineSet(degree, t.time, data, t.sourceFile.empty() ? "trajectory" : t.sourceFile);
}

}  // namespace

double calcMocoTrajectoryRms(const Table& a, const Table& b,
                             const std::vector<std::string>& labels) {
  if (labels.empty()) return 0.0;
  const SplineSet sa = splineColumns(a, labels), sb = splineColumns(b, labels);
  const double t0 = std::min(a.time.front(), b.time.front());
  const double t1 = std::max(a.time.back(), b.time.back());
  const int n = static_cast<int>(std::max(a.numRows(), b.numRows()));
  const double h = (t1 - t0) / (n - 1);
  const Eigen::Index C = static_cast<Eigen::Index>(labels.size());
  Eigen::VectorXd ya(C), yb(C);
  double integral = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = i == n - 1 ? t1 : t0 + i * h;  // the last time exactly, never past it
    const bool inA = a.time.front() <= t && t <= a.time.back();
    const bool inB = b.time.front() <= t && t <= b.time.back();
    if (inA)
      sa.calcDerivatives(0, t, ya);
    else
      ya.setZero();
    if (inB)
      sb.calcDerivatives(0, t, yb);
    else
      yb.setZero();
    const double squared = (ya - yb).squaredNorm();
    integral += (i == 0 || i == n - 1 ? 0.5 : 1.0) * h * squared;
  }
  return std::sqrt(integral / (t1 - t0) / static_cast<double>(C));
}

}  // namespace musco

#include "static_optimization/frame_kinematics.hpp"

#include <fmt/format.h>

#include "common/error.hpp"
#include "model/coupled_coordinates.hpp"
#include "signal/spline.hpp"

namespace musco {

StaticOptimizationKinematics::StaticOptimizationKinematics(const Table& coordinates,
                                                           const ModelSpec& spec,
                                                           const SoKinematicsOptions& options)
    : sourceFile_(coordinates.sourceFile),
      columns_(matchCoordinateColumns(coordinates, spec, options.allowExtraColumns)) {
  coordinates.checkConsistent();
  if (coordinates.numRows() < 6)
    throw InputError(sourceFile_, 0,
                     fmt::format("static optimization needs at least 6 rows (quintic splines), "
                                 "found {}",
                                 coordinates.numRows()));
  const int nc = static_cast<int>(spec.coordinates.size());
  std::vector<int> read;
  for (int k = 0; k < nc; ++k)
    if (columns_.source[k] == CoordinateColumns::Source::Column) read.push_back(k);
  const Table table =
      extractCoordinateTable(coordinates, spec, columns_, read, options.lowpassCutoffHz);
  time_ = table.time;
  const int N = numRows();
  const int degree = interpolatingDegree(5, N);

  q_.resize(N, nc);
  u_.setZero(N, nc);
  udot_.setZero(N, nc);
  for (int k = 0; k < nc; ++k) q_.col(k).setConstant(spec.coordinates[k].defaultValue);
  for (std::size_t j = 0; j < read.size(); ++j)
    q_.col(read[j]) = table.data.col(static_cast<Eigen::Index>(j));
  if (!read.empty()) {
    const SplineSet qSpline(degree, time_, table.data, sourceFile_, GcvFit::OpenSimSearch);
    Eigen::VectorXd d1(static_cast<Eigen::Index>(read.size()));
    for (int i = 0; i < N; ++i) {
      qSpline.calcDerivatives(1, time_[i], d1);
      for (std::size_t j = 0; j < read.size(); ++j)
        u_(i, read[j]) = d1[static_cast<Eigen::Index>(j)];
    }
  }
  const CoordinateCouplers couplers(spec);
  if (couplers.numCouplers() > 0) {
    Eigen::VectorXd q(nc), u(nc);
    for (int i = 0; i < N; ++i) {
      q = q_.row(i).transpose();
      u = u_.row(i).transpose();
      couplers.complete(q, &u, nullptr);
      q_.row(i) = q.transpose();
      u_.row(i) = u.transpose();
    }
  }
  const SplineSet uSpline(degree, time_, u_, sourceFile_ + " (speeds)", GcvFit::OpenSimSearch);
  Eigen::VectorXd d1(nc);
  for (int i = 0; i < N; ++i) {
    uSpline.calcDerivatives(1, time_[i], d1);
    udot_.row(i) = d1.transpose();
  }
}

std::vector<int> StaticOptimizationKinematics::selectFrames(double t0, double t1,
                                                            int stepInterval) const {
  if (stepInterval < 1)
    throw InputError(fmt::format("step interval {}: expected an integer ≥ 1", stepInterval));
  if (!(t0 <= t1) || t1 < time_.front() || t0 > time_.back())
    throw InputError(sourceFile_, 0,
                     fmt::format("the time window [{}, {}] does not overlap the table's rows "
                                 "[{}, {}]",
                                 t0, t1, time_.front(), time_.back()));
  auto lastAtOrBefore = [this](double t) {
    int index = 0;
    for (int i = 0; i < numRows(); ++i)
      if (time_[i] <= t) index = i;
    return index;
  };
  const int i0 = lastAtOrBefore(t0), i1 = lastAtOrBefore(t1);
  std::vector<int> frames;
  for (int i = i0; i <= i1; ++i)
    if (i == i0 || i == i1 || i % stepInterval == 0) frames.push_back(i);
  return frames;
}

}  // namespace musco

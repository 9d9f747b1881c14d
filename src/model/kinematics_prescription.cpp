#include "model/kinematics_prescription.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace musco {

PrescribedKinematics::PrescribedKinematics(const Table& coordinates, const ModelSpec& spec,
                                           const KinematicsOptions& options)
    : sourceFile_(coordinates.sourceFile),
      columns_(matchCoordinateColumns(coordinates, spec, options.allowExtraColumns)),
      couplers_(spec) {
  coordinates.checkConsistent();
  if (coordinates.numRows() < 2)
    throw InputError(sourceFile_, 0,
                     "the coordinates table needs at least 2 rows, found " +
                         std::to_string(coordinates.numRows()));
  const int n = numCoordinates();
  defaults_.resize(n);
  for (int k = 0; k < n; ++k) {
    defaults_[k] = spec.coordinates[k].defaultValue;
    if (columns_.source[k] == CoordinateColumns::Source::Column) readCoordinates_.push_back(k);
  }
  fileStart_ = coordinates.time.front();
  fileEnd_ = coordinates.time.back();

  const Table table = extractCoordinateTable(coordinates, spec, columns_, readCoordinates_,
                                             options.lowpassCutoffHz);
  const int degree = interpolatingDegree(5, static_cast<int>(table.time.size()));
  spline_ = SplineSet(degree, table.time, table.data, sourceFile_);
  const auto m = static_cast<Eigen::Index>(readCoordinates_.size());
  s0_.resize(m);
  s1_.resize(m);
  s2_.resize(m);
}

void PrescribedKinematics::calc(double t, Eigen::VectorXd& q, Eigen::VectorXd& u,
                                Eigen::VectorXd& udot) const {
  q = defaults_;
  u.setZero(numCoordinates());
  udot.setZero(numCoordinates());
  if (!readCoordinates_.empty()) spline_.calc(t, s0_, s1_, s2_);
  for (std::size_t j = 0; j < readCoordinates_.size(); ++j) {
    const int k = readCoordinates_[j];
    const auto i = static_cast<Eigen::Index>(j);
    q[k] = s0_[i];
    u[k] = s1_[i];
    udot[k] = s2_[i];
  }
  couplers_.complete(q, &u, &udot);
}

std::vector<int> PrescribedKinematics::selectFrames(double t0, double t1) const {
  const double tol = 1e-9;
  if (!(t0 <= t1))
    throw InputError(sourceFile_, 0,
                     fmt::format("the time window [{:g}, {:g}] s is reversed: its end precedes its "
                                 "start (--t1 before --t0)",
                                 t0, t1));
  if (t0 < fileStart_ - tol || t1 > fileEnd_ + tol)
    throw InputError(sourceFile_, 0,
                     "the time window [" + std::to_string(t0) + ", " + std::to_string(t1) +
                         "] s must lie inside the data [" + std::to_string(fileStart_) + ", " +
                         std::to_string(fileEnd_) + "] s");
  const std::vector<double>& time = rowTimes();
  const double ts = std::max(time.front(), t0);
  const double te = std::min(time.back(), t1);
  auto lastAtOrBefore = [&time](double t) {
    int index = 0;
    for (int i = 0; i < static_cast<int>(time.size()); ++i)
      if (time[i] <= t) index = i;
    return index;
  };
  const int is = lastAtOrBefore(ts), ie = lastAtOrBefore(te);
  std::vector<int> frames;
  for (int i = is; i <= ie; ++i) frames.push_back(i);
  return frames;
}

}  // namespace musco

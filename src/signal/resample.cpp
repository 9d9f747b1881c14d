#include "signal/resample.hpp"

#include <fmt/format.h>

#include <limits>

#include "common/error.hpp"
#include "signal/spline.hpp"

namespace musco {

double minTimeStep(const std::vector<double>& time) {
  if (time.size() < 2)
    throw InputError(fmt::format("time step: needs at least 2 samples, got {}", time.size()));
  double step = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < time.size(); ++i) step = std::min(step, time[i] - time[i - 1]);
  return step;
}

bool needsResampling(const std::vector<double>& time) {
  const double T = minTimeStep(time);
  const double average = (time.back() - time.front()) / double(time.size() - 1);
  return average - T > std::numeric_limits<double>::epsilon();
}

std::vector<double> uniformGrid(double first, double last, double step) {
  if (!(step > 0.0))
    throw InputError(fmt::format("resampling: the time step must be positive, got {}", step));
  std::vector<double> grid;
  grid.reserve(static_cast<size_t>((last - first) / step) + 2);
  for (double t = first; t <= last; t += step) grid.push_back(t);
  return grid;
}

ResampledSignal resampleUniform(const std::vector<double>& time, const Eigen::MatrixXd& data,
                                double step, int degree) {
  if (data.rows() != static_cast<long>(time.size()))
    throw InputError(
        fmt::format("resampling: {} times but {} rows of data", time.size(), data.rows()));
  const SplineSet splines(degree, time, data, "resampling");
  ResampledSignal out;
  out.time = uniformGrid(time.front(), time.back(), step);
  out.data.resize(static_cast<long>(out.time.size()), data.cols());
  Eigen::VectorXd row(data.cols());
  for (size_t i = 0; i < out.time.size(); ++i) {
    splines.calcDerivatives(0, out.time[i], row);
    out.data.row(static_cast<long>(i)) = row.transpose();
  }
  return out;
}

}  // namespace musco

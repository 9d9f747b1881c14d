#include "signal/lowpass_filter.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

FilteredSignal lowpassOpenSim(const std::vector<double>& time, const Eigen::MatrixXd& data,
                              double cutoffHz) {
  const int n = static_cast<int>(time.size());
  if (data.rows() != n)
    throw InputError(fmt::format("low-pass filter: {} times but {} rows of data", n, data.rows()));
  if (n < 4) throw InputError(fmt::format("low-pass filter: needs at least 4 rows, got {}", n));
  if (!(cutoffHz > 0.0))
    throw InputError(
        fmt::format("low-pass filter: cut-off frequency must be positive, got {} Hz", cutoffHz));
  for (int i = 1; i < n; ++i)
    if (!(time[i] > time[i - 1]))
      throw InputError(fmt::format(
          "low-pass filter: times must be strictly increasing, but row {} has {} after {}", i,
          time[i], time[i - 1]));

  FilteredSignal out;
  out.padRows = n / 2;
  out.time = padReflect(time, out.padRows);
  Eigen::MatrixXd padded = padReflectRows(data, out.padRows);
  out.step = minTimeStep(out.time);
  if (needsResampling(out.time)) {
    ResampledSignal r = resampleUniform(out.time, padded, out.step, 5);
    out.time = std::move(r.time);
    padded = std::move(r.data);
    out.resampled = true;
  }

  const int rows = static_cast<int>(out.time.size());
  const ButterworthCoefficients k = butterworthLowpass3(out.step, cutoffHz);
  out.data.resize(rows, padded.cols());
  std::vector<double> work(rows);
  // Columns of a column-major matrix are contiguous.
  for (long j = 0; j < padded.cols(); ++j)
    iirForwardBackward(k, padded.col(j).data(), rows, out.data.col(j).data(), work.data());
  return out;
}

}  // namespace musco

#include "transcription/mesh.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"

namespace musco {

const char* toString(Scheme scheme) {
  return scheme == Scheme::Trapezoidal ? "trapezoidal" : "hermite-simpson";
}

Mesh Mesh::create(const TranscriptionOptions& options, double initialTime, double finalTime) {
  if (!(finalTime > initialTime))
    throw Error(
        fmt::format("mesh: final time {} must exceed initial time {}", finalTime, initialTime));
  Mesh mesh;
  mesh.initialTime = initialTime;
  mesh.finalTime = finalTime;
  mesh.pointsPerInterval = options.scheme == Scheme::Trapezoidal ? 1 : 2;
  if (options.numIntervals > 0) {
    mesh.numIntervals = options.numIntervals;
  } else {
    if (!(options.meshInterval > 0))
      throw Error(fmt::format("mesh: mesh interval {} must be positive", options.meshInterval));
    const double ratio = (finalTime - initialTime) / options.meshInterval;
    mesh.numIntervals = std::max(1, static_cast<int>(std::ceil(ratio - 1e-9)));
  }
  return mesh;
}

double Mesh::gridTime(int k) const {
  const int last = numGridPoints() - 1;
  if (k == last) return finalTime;
  return initialTime + (finalTime - initialTime) * static_cast<double>(k) / last;
}

std::vector<double> Mesh::gridTimes() const {
  std::vector<double> t(numGridPoints());
  for (int k = 0; k < numGridPoints(); ++k) t[k] = gridTime(k);
  return t;
}

std::vector<double> gridTimes(const TranscriptionOptions& options, double initialTime,
                              double finalTime) {
  return Mesh::create(options, initialTime, finalTime).gridTimes();
}

}  // namespace musco

#include "inverse/muscle_redundancy_data.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

void MuscleRedundancyData::validate(int numMuscles, int numActuators) const {
  const int G = numGridPoints(), E = numCoordinates();
  auto check = [](bool ok, const std::string& what) {
    if (!ok) throw Error("muscle redundancy data: " + what);
  };
  check(G >= 2, fmt::format("{} grid points, need at least 2", G));
  check(static_cast<int>(coordinateIndices.size()) == E, "coordinate indices and names differ");
  check(netForces.rows() == G && netForces.cols() == E,
        fmt::format("net forces are {}×{}, expected {}×{}", netForces.rows(), netForces.cols(), G,
                    E));
  check(muscleLengths.rows() == G && muscleLengths.cols() == numMuscles,
        "muscle lengths have the wrong size");
  check(muscleSpeeds.rows() == G && muscleSpeeds.cols() == numMuscles,
        "muscle speeds have the wrong size");
  check(static_cast<int>(momentArms.size()) == G, "moment arms: one matrix per grid point");
  check(static_cast<int>(actuatorGains.size()) == G, "actuator gains: one matrix per grid point");
  for (int k = 0; k < G; ++k) {
    check(momentArms[k].rows() == E && momentArms[k].cols() == numMuscles,
          fmt::format("moment arms at grid point {} have the wrong size", k));
    check(actuatorGains[k].rows() == E && actuatorGains[k].cols() == numActuators,
          fmt::format("actuator gains at grid point {} have the wrong size", k));
  }
}

}  // namespace musco

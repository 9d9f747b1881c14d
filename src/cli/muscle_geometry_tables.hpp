#pragma once
// The tables of `musco geometry` (and Python's Model.geometry): at every frame of a coordinates
// table, q from the interpolating spline of prescribeCoordinates (the row values without a
// filter) and u its derivative, each muscle's lMT(q) in `/forceset/<m>|length` (m) and, when
// asked, its moment arms r_k(q) in `/forceset/<m>|moment_arm_<coordinate>` (m, or dimensionless
// for a translation) by the chosen definition (model/geometry_batch.hpp): −∂lMT/∂q_k
// ("derivative") or OpenSim's unit-tension computeMomentArm ("opensim").
#include <string>

#include "cli/coordinates_options.hpp"
#include "io/model_spec.hpp"
#include "io/table.hpp"

namespace musco::cli {

struct MuscleGeometryTables {
  Table lengths;
  Table momentArms;  ///< empty unless asked for
  int numCoordinates = 0;
};

/// `definition`: "derivative" or "opensim", else InputError naming `definitionOption` (the
/// option or argument that gave it). InputError naming the model when it has no muscles.
MuscleGeometryTables makeMuscleGeometryTables(const ModelSpec& spec, const Table& coordinates,
                                              const CoordinatesOptions& o,
                                              const std::string& definition,
                                              const std::string& definitionOption, bool withArms);

}  // namespace musco::cli

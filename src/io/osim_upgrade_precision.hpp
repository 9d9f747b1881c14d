#pragma once
// What OpenSim 4 does to the numbers of a 3.x model (document Version < 30500) while it upgrades
// the XML in memory: the values it moves into 4.x elements are printed through a std::ostream at
// the default precision, i.e. to 6 significant digits ("%g"), and read back. Affected:
//   - joint frames: location_in_parent, orientation_in_parent, location, orientation become the
//     translation/orientation of the new PhysicalOffsetFrames (Joint::updateFromXMLNode,
//     XMLDocument::addPhysicalOffsetFrame30505_30517);
//   - body inertias: inertia_xx … inertia_yz become the 4.x `inertia` Vec6
//     (Body::updateFromXMLNode).
// Everything else (masses, mass centers, path points, wrap objects, functions) is read as
// written. OpenSim's results on 3.x files, its test references included, are those of the
// rounded model: on gait10dof18musc the joint frames move by up to 2.1e-7 m (the back; the
// ankles 1.1e-7 m: tests/io/osim_upgrade_precision_test.cpp), which moved muscle lengths by 1.5e-7
// m and inverse-dynamics moments by ~1e-6 of their peak before we did the same
// (tests/model/geometry_reference_test.cpp, id_reference_test.cpp).
#include <array>

namespace musco::internal {

/// x printed with 6 significant digits and read back: the value OpenSim 4 uses for a number it
/// carries over from 3.x syntax.
double roundAsOpenSimUpgrade(double x);

inline std::array<double, 3> roundAsOpenSimUpgrade(std::array<double, 3> v) {
  for (double& x : v) x = roundAsOpenSimUpgrade(x);
  return v;
}

}  // namespace musco::internal

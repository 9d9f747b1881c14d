#pragma once
// The InverseOptions of the bundled example setups (examples/*.toml), for tests that run them
// through the library.
#include <string>

#include "inverse/inverse_options.hpp"

namespace musco::test {

inline std::string sourceFile(const std::string& path) {
  return std::string(MUSCO_SOURCE_DIR) + "/" + path;
}

/// examples/rajagopal18_inverse.toml
inline InverseOptions rajagopal18Preset() {
  InverseOptions o;
  o.model = sourceFile("models/rajagopal18/subject_walk_armless_18musc.osim");
  o.kinematics = sourceFile("data/rajagopal18/subject_walk_armless_coordinates.mot");
  o.externalLoads = sourceFile("data/rajagopal18/subject_walk_armless_external_loads.xml");
  o.weld = {"subtalar_r", "subtalar_l", "mtp_r", "mtp_l"};
  o.ignorePassive = true;
  o.tendon = TendonChoice::Model;
  o.filterHz = 6;
  o.allowExtraColumns = true;
  o.t0 = 0.45;
  o.t1 = 1.0;
  o.meshInterval = 0.025;
  o.tolerance = 1e-4;
  o.constraintTolerance = 1e-4;
  o.progress = false;
  return o;
}

/// examples/rajagopal80_inverse.toml
inline InverseOptions rajagopal80Study() {
  InverseOptions o;
  o.model = sourceFile("models/rajagopal80/subject_walk_armless.osim");
  o.kinematics = sourceFile("data/rajagopal80/coordinates.sto");
  o.externalLoads = sourceFile("data/rajagopal80/grf_walk.xml");
  o.filterHz = 6;
  o.allowExtraColumns = true;
  o.tendon = TendonChoice::Rigid;
  o.activeWidthScale = 1.5;
  o.ignorePassive = true;
  o.reserves = 1;
  o.t0 = 0.81;
  o.t1 = 1.79;
  o.meshInterval = 0.02;
  o.progress = false;
  return o;
}

/// examples/rajagopal80_fbp_inverse.toml (OpenSim Moco 4.5's exampleMocoInverse), with Moco's
/// FunctionBasedPaths or (`functionBasedPaths` false) the model's GeometryPaths.
inline InverseOptions rajagopal80MocoExample(bool functionBasedPaths) {
  InverseOptions o = rajagopal80Study();  // the same muscle settings, reserves and mesh
  o.model = sourceFile("models/rajagopal80_fbp/subject_walk_scaled.osim");
  o.kinematics = sourceFile("data/rajagopal80_fbp/coordinates.sto");
  o.externalLoads = sourceFile("data/rajagopal80_fbp/grf_walk.xml");
  if (functionBasedPaths)
    o.functionBasedPaths =
        sourceFile("data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml");
  o.filterHz = -1.0;            // Moco's example does not filter the coordinates
  o.weld = {"mtp_r", "mtp_l"};  // the coordinates file has no mtp columns: held at 0
  o.t0 = 0.48;
  o.t1 = 1.61;
  return o;
}

/// examples/gait10dof18musc_inverse.toml
inline InverseOptions gait10dof18muscCycle() {
  InverseOptions o;
  o.model = sourceFile("models/gait10dof18musc/subject01.osim");
  o.kinematics = sourceFile("data/gait10dof18musc/subject01_walk_IK.mot");
  o.externalLoads = sourceFile("data/gait10dof18musc/subject01_walk_grf.xml");
  o.filterHz = 6;
  o.reserves = 10;
  o.t0 = 0.62;
  o.t1 = 1.85;
  o.progress = false;
  return o;
}

}  // namespace musco::test

#pragma once
// ExternalLoads: the ground reaction forces of an OpenSim ExternalLoads `.xml` file and its GRF
// table (../shared/docs/opensim-formats.md §2, opensim-algorithms.md §4 "ExternalForce").
//
// Each ExternalForce applies, at time t,
//   F_G = R_{G,Fexp} · F(t)   (N) at the point p(t) (m, expressed in point_expressed_in_body;
//                              the body origin if there is no point identifier) on
//                              applied_to_body, plus the free torque R_{G,Fexp} · T(t) (N·m);
// F, p and T are three columns each of the data table, found by PREFIX match of the force,
// point and torque identifiers against the column labels: each identifier must match exactly
// three columns, taken as x, y, z in file order. (Interpolation in time is signal/'s job.)
//
// Read from OpenSimDocument/ExternalLoads/objects/ExternalForce (any document version,
// 20302 included; values are trimmed): name, applied_to_body, force_expressed_in_body and
// point_expressed_in_body (default ground), force_identifier, point_identifier,
// torque_identifier, isDisabled (3.x) / appliesForce (4.x); data_source_name is ignored.
// <datafile> is relative to the XML file's folder. The GRF table is read raw (no unit
// conversion: its inDegrees flag is meaningless).
#include <array>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace musco {

struct ExternalForceSpec {
  std::string name;
  bool appliesForce = true;  ///< false if isDisabled=true or appliesForce=false
  std::string appliedToBody;
  std::string forceExpressedInBody = "ground";
  std::string pointExpressedInBody = "ground";
  std::string forceIdentifier, pointIdentifier, torqueIdentifier;  ///< empty if absent
  int line = 0;  ///< line of the <ExternalForce> element in the XML file

  /// Column indices into ExternalLoads::data, x, y, z; −1 when the identifier is empty.
  std::array<Eigen::Index, 3> forceColumns{-1, -1, -1};
  std::array<Eigen::Index, 3> pointColumns{-1, -1, -1};
  std::array<Eigen::Index, 3> torqueColumns{-1, -1, -1};

  bool hasForce() const { return forceColumns[0] >= 0; }
  bool hasPoint() const { return pointColumns[0] >= 0; }
  bool hasTorque() const { return torqueColumns[0] >= 0; }
};

struct ExternalLoads {
  std::string name;
  std::string sourceFile;   ///< the XML file
  int documentVersion = 0;  ///< OpenSimDocument Version (0 if absent)
  std::string dataFile;     ///< the GRF table's path, resolved against the XML's folder
  std::vector<ExternalForceSpec> forces;
  Table data;
};

/// Reads the XML file and its data table and resolves every identifier's columns. Throws
/// InputError naming the XML file (and line, ExternalForce and identifier) on a missing file,
/// malformed XML, a missing or unreadable <datafile>, an unknown boolean, a force with neither
/// force nor torque identifier, or an identifier that does not match exactly 3 columns.
ExternalLoads readExternalLoads(const std::string& path);

/// The columns of `table` whose label starts with `prefix`, in file order.
std::vector<Eigen::Index> columnsWithPrefix(const Table& table, const std::string& prefix);

/// Checks the body names against a model's bodies ("name" or "./bodyset/name" accepted;
/// "ground" always exists) and rewrites them to the bare name. An unknown applied_to_body
/// throws InputError naming the XML file, the force and the body; an unknown expressed-in
/// frame is replaced by "ground" with a warning, as OpenSim does.
void validateBodies(ExternalLoads& loads, const std::vector<std::string>& bodyNames);

}  // namespace musco

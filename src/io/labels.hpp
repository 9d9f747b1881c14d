#pragma once
// Column labels of OpenSim tables (../shared/docs/opensim-formats.md §1,
// opensim-algorithms.md §4 step 4). A label is either a bare name or a component path:
//   hip_flexion_r                         bare coordinate name (IK output)
//   /jointset/hip_r/hip_flexion_r/value   coordinate value (Moco, state files)
//   /jointset/hip_r/hip_flexion_r/speed   coordinate speed: never a value column
//   /forceset/soleus_r/activation         muscle state
//   /forceset/soleus_r|length             muscle output (component path '|' output name)
//
// Degree conversion follows OpenSim (SimbodyEngine::convertDegreesToRadians): a column belongs
// to the coordinate named by its full label, else by its last path element, else by its
// second-to-last element; it is multiplied by π/180 only if that coordinate is rotational.
// Translations stay in metres. GRF tables often say inDegrees=yes meaninglessly: callers never
// call convertDegreesToRadians on GRF tables.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace musco {

/// A label split into its component path elements and output name:
/// "/forceset/soleus_r|length" → path {forceset, soleus_r}, output "length";
/// "/jointset/hip_r/hip_flexion_r/value" → path {jointset, hip_r, hip_flexion_r, value},
/// output ""; "hip_flexion_r" → path {hip_flexion_r}, output "".
struct ParsedLabel {
  std::vector<std::string> path;
  std::string output;
};
ParsedLabel parseLabel(const std::string& label);

/// The names OpenSim tries, in order, to find the coordinate a column belongs to: the full
/// label, its last path element, its second-to-last path element (duplicates removed).
std::vector<std::string> coordinateNameCandidates(const std::string& label);

/// True if `label` holds the value of coordinate `coordinate`: the label is the bare name,
/// a path ending in `<coordinate>/value`, or a path whose last element is the name. Speeds
/// (`.../<coordinate>/speed`) never match.
bool isCoordinateValueLabel(const std::string& label, const std::string& coordinate);

/// The column holding coordinate `coordinate`'s value. An exact label match wins; otherwise
/// the unique path match. Throws InputError (naming the file and both columns) if two path
/// labels match.
std::optional<Eigen::Index> findCoordinateColumn(const Table& table, const std::string& coordinate);

/// True if `label` holds output `output` of component `component`: `.../<component>/<output>`
/// or `.../<component>|<output>`; with acceptBareName, the bare `<component>` too (static
/// optimization files label activations by muscle name only).
bool isComponentOutputLabel(const std::string& label, const std::string& component,
                            const std::string& output, bool acceptBareName = false);

/// The unique column holding `output` of `component` (throws InputError if several match).
std::optional<Eigen::Index> findComponentOutputColumn(const Table& table,
                                                      const std::string& component,
                                                      const std::string& output,
                                                      bool acceptBareName = false);

/// If table.inDegrees, multiplies by π/180 every column whose coordinate (found by
/// coordinateNameCandidates, first candidate for which `isRotationalCoordinate` is true) is
/// rotational, then sets inDegrees = false. Returns the number of columns converted. Speed
/// columns of rotational coordinates convert too (deg/s → rad/s), as in OpenSim.
int convertDegreesToRadians(Table& table,
                            const std::function<bool(const std::string&)>& isRotationalCoordinate);

}  // namespace musco

#pragma once
// Which column of a coordinates table holds which model coordinate (opensim-formats.md §1,
// §3.1; opensim-algorithms.md §4 steps 4–6), with musco's stricter rules:
//   - a coordinate matches its bare name or a `/jointset/<j>/<c>/value` path (io/labels.hpp);
//   - a coupler-dependent coordinate is ALWAYS derived from its coupler, never read (the
//     Rajagopal `knee_angle_*_beta` columns are in the wrong units); its column is consumed;
//   - a missing coordinate is an InputError unless it is locked (then its default value is
//     used) or a coupler dependent;
//   - a column that matches no coordinate is an InputError unless allowExtraColumns.
#include <string>
#include <vector>

#include "io/model_spec.hpp"
#include "io/table.hpp"

namespace musco {

struct CoordinateColumns {
  enum class Source { Column, Default, Coupler };
  std::vector<Source> source;        ///< per coordinate
  std::vector<int> column;           ///< per coordinate: table column, or −1
  std::vector<std::string> ignored;  ///< labels used by no coordinate (extra or dependent)
};

/// Throws InputError naming the table file and every missing coordinate (or every extra
/// column when !allowExtraColumns).
CoordinateColumns matchCoordinateColumns(const Table& table, const ModelSpec& spec,
                                         bool allowExtraColumns);

/// The columns of the coordinates `read` (indices into spec.coordinates, in that order) as a
/// table labelled by coordinate name, low-pass filtered over the whole table when
/// lowpassCutoffHz > 0 (signal/lowpass_filter: OpenSim's padding and IIR, padded rows kept),
/// then rotational coordinates converted to radians if the table is in degrees.
Table extractCoordinateTable(const Table& coordinates, const ModelSpec& spec,
                             const CoordinateColumns& columns, const std::vector<int>& read,
                             double lowpassCutoffHz);

}  // namespace musco

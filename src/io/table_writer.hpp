#pragma once
// Writer for tables in OpenSim's STO v3 dialect, which OpenSim's Storage, STOFileAdapter, the
// GUI and its scripts all open (../shared/docs/opensim-formats.md §1):
//   [name line, if the table has a name]
//   DataType=double / version=3 / OpenSimVersion=4.5 / inDegrees=yes|no
//   the table's other metadata key=value lines (version, nRows, nColumns, DataType,
//   OpenSimVersion and inDegrees from a file read earlier are replaced, not repeated)
//   musco_version=<version>
//   endheader
//   time<TAB>label1<TAB>...
//   one row per frame, tab separated, each value the shortest text that reads back to the
//   same double (at most 17 significant digits, like %.17g).
// The file is written to a temporary file in the destination folder and renamed over the
// destination only once complete, so a failure never leaves partial output and never
// clobbers an existing file.
#include <string>

#include "io/table.hpp"

namespace musco {

/// Throws InputError if the destination folder does not exist, musco::Error on a table
/// whose sizes disagree or whose time is not finite and strictly increasing, a label
/// containing a tab or line break, or an I/O failure.
void writeTable(const std::string& path, const Table& table);

/// The text writeTable would write.
std::string formatTable(const Table& table);

}  // namespace musco

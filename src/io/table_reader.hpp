#pragma once
// Reader for OpenSim table files (`.sto`, `.mot`), all three header dialects
// (../shared/docs/opensim-formats.md §1):
//   Storage v1:  <name> / version=1 / nRows= / nColumns= / inDegrees= / free text / endheader
//   STO v3:      key=value lines only (DataType=double, version=3, ...) / endheader
//   legacy .mot: name <n> / datacolumns N / datarows N / range t0 t1 / endheader
// then one tab-separated label line starting with `time`, then data rows whose values are
// separated by any white space. nRows/nColumns/datarows/datacolumns are never trusted. Line
// ends may be LF, CRLF or CR.
//
// inDegrees comes from the header; a header without a version line (legacy .mot) is assumed
// to be in degrees, as OpenSim's Storage does. Callers convert only rotational coordinate
// columns (labels.hpp) and never GRF tables, whose inDegrees flag is meaningless.
//
// Bad input throws InputError "file:line: what was expected": file not found, no endheader,
// no label line, ragged rows, non-numeric cells (naming the column), time not increasing
// (naming both times), duplicate labels, no data rows.
#include <string>

#include "io/table.hpp"

namespace musco {

Table readTable(const std::string& path);

/// Parses table text as if read from `path` (used by readTable; handy for tests).
Table parseTable(const std::string& text, const std::string& path);

}  // namespace musco

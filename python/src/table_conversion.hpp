#pragma once
// musco::Table ⇄ the plain Python dict python/musco/tables.py turns into a DataFrame:
//   {"name": str, "source_file": str, "dialect": str, "in_degrees": bool,
//    "metadata": [(key, value), ...] (header key=value lines, file order),
//    "time": float64[N] (s), "labels": [str] * M, "data": float64[N, M]}
#include <pybind11/pybind11.h>

#include "io/table.hpp"

namespace musco::python {

pybind11::dict tableToDict(const Table& table);
/// Throws musco::Error when the sizes disagree (Table::checkConsistent).
Table tableFromDict(const pybind11::dict& table);

}  // namespace musco::python

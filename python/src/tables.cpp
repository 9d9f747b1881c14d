// read_table / write_table: the C++ reader and writer of OpenSim tables (io/table_reader.hpp,
// io/table_writer.hpp), so Python reads and writes exactly what the command line does.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "table_conversion.hpp"

namespace py = pybind11;

namespace musco::python {

void bindTables(py::module_& m) {
  m.def(
      "read_table", [](const std::string& path) { return tableToDict(readTable(path)); },
      py::arg("path"),
      "Reads an OpenSim .sto/.mot table (any of the three header dialects) as a dict "
      "(table_conversion.hpp). Raises musco.InputError naming the file and line.");
  m.def(
      "write_table",
      [](const std::string& path, const py::dict& table) {
        writeTable(path, tableFromDict(table));
      },
      py::arg("path"), py::arg("table"),
      "Writes a table dict as STO v3, exactly as the command line writes its tables (a "
      "temporary file renamed at the end).");
  m.def(
      "format_table", [](const py::dict& table) { return formatTable(tableFromDict(table)); },
      py::arg("table"), "The text write_table would write.");
}

}  // namespace musco::python

#include "table_conversion.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace musco::python {

py::dict tableToDict(const Table& t) {
  py::dict d;
  d["name"] = t.name;
  d["source_file"] = t.sourceFile;
  d["dialect"] = toString(t.dialect);
  d["in_degrees"] = t.inDegrees;
  d["metadata"] = t.metadata;
  d["time"] = py::array_t<double>(static_cast<py::ssize_t>(t.time.size()), t.time.data());
  d["labels"] = t.labels;
  d["data"] = t.data;
  return d;
}

Table tableFromDict(const py::dict& d) {
  Table t;
  if (d.contains("name")) t.name = d["name"].cast<std::string>();
  if (d.contains("source_file")) t.sourceFile = d["source_file"].cast<std::string>();
  if (d.contains("metadata"))
    t.metadata = d["metadata"].cast<std::vector<std::pair<std::string, std::string>>>();
  if (d.contains("in_degrees")) t.inDegrees = d["in_degrees"].cast<bool>();
  t.time = d["time"].cast<std::vector<double>>();
  t.labels = d["labels"].cast<std::vector<std::string>>();
  t.data = d["data"].cast<Eigen::MatrixXd>();
  if (t.data.size() == 0) t.data.resize(static_cast<Eigen::Index>(t.time.size()), t.labels.size());
  t.checkConsistent();
  return t;
}

}  // namespace musco::python

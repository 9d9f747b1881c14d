// Model.inverse_dynamics and Model.geometry: `musco id` and `musco geometry` on a loaded model
// and a coordinates table (the same library calls and column labels as id_command.cpp and
// geometry_command.cpp), the GIL released.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "cli/coordinates_options.hpp"
#include "cli/muscle_geometry_tables.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/external_loads.hpp"
#include "loaded_model.hpp"
#include "model/applied_loads.hpp"
#include "model/inverse_dynamics.hpp"
#include "model/simbody_model.hpp"
#include "table_conversion.hpp"

namespace py = pybind11;

namespace musco::python {
namespace {

cli::CoordinatesOptions coordinatesOptions(const ModelSpec& spec, const Table& table, double filter,
                                           bool allowExtraColumns) {
  cli::CoordinatesOptions o;
  o.model = spec.file;
  o.kinematics = table.sourceFile.empty() ? "kinematics" : table.sourceFile;
  o.filter = filter;
  o.allowExtraColumns = allowExtraColumns;
  cli::checkFilterOption(o);
  return o;
}

Table inverseDynamics(const ModelSpec& spec, const Table& coordinates,
                      const std::string& externalLoads, double filter, std::optional<double> t0,
                      std::optional<double> t1, bool allowExtraColumns) {
  const cli::CoordinatesOptions o =
      coordinatesOptions(spec, coordinates, filter, allowExtraColumns);
  const SimbodyModel model(spec);
  const PrescribedKinematics kinematics = cli::prescribeCoordinates(coordinates, spec, o);
  std::unique_ptr<AppliedLoads> loads;
  if (!externalLoads.empty())
    loads = std::make_unique<AppliedLoads>(readExternalLoads(externalLoads), spec);
  const std::vector<int> frames = kinematics.selectFrames(t0.value_or(kinematics.fileStartTime()),
                                                          t1.value_or(kinematics.fileEndTime()));
  if (loads && (kinematics.rowTimes()[frames.front()] < loads->startTime() ||
                kinematics.rowTimes()[frames.back()] > loads->endTime()))
    warning("{}: the external loads cover [{:.6g}, {:.6g}] s only; they are extrapolated",
            externalLoads, loads->startTime(), loads->endTime());
  return solveInverseDynamics(model, kinematics, loads.get(), frames);
}

std::pair<Table, Table> geometry(const ModelSpec& spec, const Table& coordinates, bool withArms,
                                 const std::string& definitionName, double filter,
                                 bool allowExtraColumns) {
  const cli::MuscleGeometryTables t = cli::makeMuscleGeometryTables(
      spec, coordinates, coordinatesOptions(spec, coordinates, filter, allowExtraColumns),
      definitionName, "moment_arm_definition", withArms);
  return {t.lengths, t.momentArms};
}

}  // namespace

void bindAnalysis(py::module_& m) {
  m.def(
      "inverse_dynamics",
      [](const std::shared_ptr<LoadedModel>& model, const py::dict& coordinates,
         const std::string& externalLoads, double filter, std::optional<double> t0,
         std::optional<double> t1, bool allowExtraColumns) {
        const Table table = tableFromDict(coordinates);
        Table tau;
        {
          py::gil_scoped_release release;
          tau =
              inverseDynamics(model->spec, table, externalLoads, filter, t0, t1, allowExtraColumns);
        }
        return tableToDict(tau);
      },
      py::arg("model"), py::arg("coordinates"), py::arg("external_loads") = "",
      py::arg("filter") = -1.0, py::arg("t0") = py::none(), py::arg("t1") = py::none(),
      py::arg("allow_extra_columns") = false, "musco id on a loaded model (table dict out).");
  m.def(
      "geometry",
      [](const std::shared_ptr<LoadedModel>& model, const py::dict& coordinates, bool momentArms,
         const std::string& definition, double filter, bool allowExtraColumns) {
        const Table table = tableFromDict(coordinates);
        std::pair<Table, Table> out;
        {
          py::gil_scoped_release release;
          out = geometry(model->spec, table, momentArms, definition, filter, allowExtraColumns);
        }
        return py::make_tuple(tableToDict(out.first),
                              momentArms ? py::object(tableToDict(out.second)) : py::none());
      },
      py::arg("model"), py::arg("coordinates"), py::arg("moment_arms") = true,
      py::arg("moment_arm_definition") = "derivative", py::arg("filter") = -1.0,
      py::arg("allow_extra_columns") = false,
      "musco geometry on a loaded model: (lengths, moment arms or None) table dicts.");
}

}  // namespace musco::python

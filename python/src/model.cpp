// Model: an OpenSim model read into a ModelSpec, with the edits `musco inverse` applies, in its
// order (function-based paths, removed muscles, extra actuators, welds, reserves:
// inverse/inverse_pipeline.cpp), and its components as lists of dicts for python/musco/model.py.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.hpp"
#include "io/function_based_paths.hpp"
#include "io/model_edits.hpp"
#include "io/model_spec.hpp"
#include "io/model_summary.hpp"
#include "io/osim_reader.hpp"
#include "loaded_model.hpp"
#include "model/joint_welds.hpp"

namespace py = pybind11;

namespace musco::python {
namespace {

py::list bodies(const ModelSpec& s) {
  py::list out;
  for (const BodySpec& b : s.bodies) {
    py::dict d;
    d["name"] = b.name;
    d["mass"] = b.mass;
    d["mass_center"] = b.massCenter;
    d["inertia"] = b.inertia;
    out.append(d);
  }
  return out;
}

py::list coordinates(const ModelSpec& s) {
  py::list out;
  for (size_t c = 0; c < s.coordinates.size(); ++c) {
    const CoordinateSpec& q = s.coordinates[c];
    py::dict d;
    d["name"] = q.name;
    d["path"] = coordinatePath(s, static_cast<int>(c));
    d["joint"] = q.joint >= 0 ? s.joints[q.joint].name : std::string();
    d["motion_type"] = motionTypeName(q.motionType);
    d["default_value"] = q.defaultValue;
    d["default_speed"] = q.defaultSpeed;
    d["range_min"] = q.range[0];
    d["range_max"] = q.range[1];
    d["locked"] = q.locked;
    d["clamped"] = q.clamped;
    d["prescribed"] = q.prescribed;
    out.append(d);
  }
  return out;
}

py::list joints(const ModelSpec& s) {
  py::list out;
  for (const JointSpec& j : s.joints) {
    py::dict d;
    d["name"] = j.name;
    d["type"] = jointTypeName(j.type);
    d["parent"] = s.bodies[j.parentBody].name;
    d["child"] = s.bodies[j.childBody].name;
    std::vector<std::string> names;
    for (int c : j.coordinates) names.push_back(s.coordinates[c].name);
    d["coordinates"] = names;
    out.append(d);
  }
  return out;
}

py::list muscles(const ModelSpec& s) {
  py::list out;
  for (const MuscleSpec& m : s.muscles) {
    py::dict d;
    d["name"] = m.name;
    d["type"] = muscleTypeName(m.type);
    d["applies_force"] = m.appliesForce;
    d["max_isometric_force"] = m.maxIsometricForce;
    d["optimal_fiber_length"] = m.optimalFiberLength;
    d["tendon_slack_length"] = m.tendonSlackLength;
    d["pennation_angle_at_optimal"] = m.pennationAngleAtOptimal;
    d["max_contraction_velocity"] = m.maxContractionVelocity;
    d["ignore_tendon_compliance"] = m.ignoreTendonCompliance;
    d["activation_time_constant"] = m.activationTimeConstant;
    d["deactivation_time_constant"] = m.deactivationTimeConstant;
    d["min_control"] = m.minControl;
    d["max_control"] = m.maxControl;
    d["path"] = m.functionBasedPath
                    ? std::string("FunctionBasedPath")
                    : "GeometryPath " + std::to_string(m.path.points.size()) + " points, " +
                          std::to_string(m.path.wraps.size()) + " wraps";
    out.append(d);
  }
  return out;
}

py::list actuators(const ModelSpec& s) {
  py::list out;
  for (const ActuatorSpec& a : s.actuators) {
    py::dict d;
    d["name"] = a.name;
    d["type"] = actuatorTypeName(a.type);
    d["applies_force"] = a.appliesForce;
    d["optimal_force"] = a.optimalForce;
    d["min_control"] = a.minControl;
    d["max_control"] = a.maxControl;
    d["coordinate"] = a.coordinate >= 0 ? s.coordinates[a.coordinate].name : std::string();
    out.append(d);
  }
  return out;
}

}  // namespace

void bindModel(py::module_& m) {
  py::class_<LoadedModel, std::shared_ptr<LoadedModel>>(m, "LoadedModel",
                                                        "A model read and edited (model.cpp).")
      .def_property_readonly("name", [](const LoadedModel& l) { return l.spec.name; })
      .def_property_readonly("file", [](const LoadedModel& l) { return l.spec.file; })
      .def_property_readonly("gravity", [](const LoadedModel& l) { return l.spec.gravity; })
      .def_property_readonly("notes", [](const LoadedModel& l) { return l.notes; })
      .def_property_readonly("skipped", [](const LoadedModel& l) { return l.spec.skipped; })
      .def("bodies", [](const LoadedModel& l) { return bodies(l.spec); })
      .def("coordinates", [](const LoadedModel& l) { return coordinates(l.spec); })
      .def("joints", [](const LoadedModel& l) { return joints(l.spec); })
      .def("muscles", [](const LoadedModel& l) { return muscles(l.spec); })
      .def("actuators", [](const LoadedModel& l) { return actuators(l.spec); });

  m.def(
      "load_model",
      [](const std::string& path, const std::string& functionBasedPaths,
         const std::vector<std::string>& removed, const std::string& actuatorFile,
         const std::vector<std::string>& weld, std::optional<double> reserves,
         std::optional<double> reserveBound, bool reservesAllCoordinates) {
        auto l = std::make_shared<LoadedModel>();
        py::gil_scoped_release release;
        l->spec = readOsim(path);
        if (!functionBasedPaths.empty()) applyFunctionBasedPathSet(functionBasedPaths, l->spec);
        if (!removed.empty()) removeMuscles(l->spec, removed);
        if (!actuatorFile.empty()) appendActuators(l->spec, actuatorFile);
        if (!weld.empty()) weldJoints(l->spec, weld);
        if (reserves) {
          const ReservesAdded added =
              addReserveActuators(l->spec, *reserves, reserveBound,
                                  reservesAllCoordinates ? ReserveRule::AllCoordinates
                                                         : ReserveRule::SkipActuatedCoordinates);
          l->notes.push_back(describeReserves(added, *reserves));
        }
        return l;
      },
      py::arg("path"), py::arg("function_based_paths") = "",
      py::arg("remove_muscles") = std::vector<std::string>(), py::arg("actuators") = "",
      py::arg("weld") = std::vector<std::string>(), py::arg("reserves") = py::none(),
      py::arg("reserve_bound") = py::none(), py::arg("reserves_all_coordinates") = false,
      "Reads an .osim model and applies the edits in `musco inverse`'s order.");
}

}  // namespace musco::python

#pragma once
// The state the `.osim` readers share while filling one ModelSpec: the file (for line numbers)
// and name → index tables for bodies, coordinates and wrap objects, with reference resolvers
// that fail with the referring element's line when a name dangles. Internal to io/osim_*.
#include <map>
#include <string>

#include "io/model_spec.hpp"
#include "io/osim_xml.hpp"

namespace musco::internal {

struct OsimContext {
  const XmlFile& xml;
  ModelSpec& spec;
  std::map<std::string, int> bodies;       ///< includes ground (0)
  std::map<std::string, int> coordinates;  ///< filled once joints are in tree order
  std::map<std::string, int> wraps;
  std::map<std::string, std::string> unsupportedWraps;  ///< name → element type

  /// A body by name or path ("/bodyset/X", "/ground", "../X", "X"). `what` names the
  /// property in the message ("socket_parent_frame").
  int body(pugi::xml_node at, const std::string& ref, const std::string& what) const;
  /// A coordinate by name or path ("/jointset/hip_r/hip_flexion_r"); -1 for an empty ref.
  int coordinate(pugi::xml_node at, const std::string& ref, const std::string& what) const;
  int wrapObject(pugi::xml_node at, const std::string& name) const;

  /// 3.x `isDisabled` is the negation of 4.x `appliesForce` (and of `isEnforced`).
  bool enabled(pugi::xml_node element, const char* property4) const;
  void skip(pugi::xml_node element, const std::string& where);
};

// Topic readers (osim_*.cpp), called by readOsim in this order.
void readBodies(OsimContext& ctx, pugi::xml_node model);
void readJoints(OsimContext& ctx, pugi::xml_node model);  // + coordinates, tree order
void readConstraints(OsimContext& ctx, pugi::xml_node model);
void readForces(OsimContext& ctx, pugi::xml_node model);
void readGeometryPath(const OsimContext& ctx, pugi::xml_node path, GeometryPathSpec& out);
/// A <FunctionBasedPath> (io/function_based_paths.hpp); coordinates resolved in `spec`.
FunctionBasedPathSpec readFunctionBasedPath(const XmlFile& xml, pugi::xml_node path,
                                            const ModelSpec& spec);

/// Actuator elements (CoordinateActuator, PointActuator, TorqueActuator); false if `element`
/// is none of them. Shared by the model reader and appendActuators.
bool readActuator(const OsimContext& ctx, pugi::xml_node element, ActuatorSpec& out);

// Functions (osim_functions.cpp).
bool isFunctionType(const std::string& tag);
/// Parses a function element (<LinearFunction>, <SimmSpline>, …); unknown type → error.
FunctionSpec readFunctionElement(const XmlFile& xml, pugi::xml_node fn);
/// The function property `name` of `parent` in either form: 3.x `<name><X>…</X></name>` or
/// 4.x `<X name="name">`. Absent or empty → nullopt; an unknown type inside → error.
std::optional<FunctionSpec> readFunctionProperty(const XmlFile& xml, pugi::xml_node parent,
                                                 const char* name);

}  // namespace musco::internal

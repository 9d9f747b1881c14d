// readOsim: the document walk (OpenSimDocument/Model) and the shared reference resolvers.
// Topic readers live in osim_bodies, osim_joints, osim_constraints, osim_forces,
// osim_muscles, osim_paths and osim_functions.
#include "io/osim_reader.hpp"

#include <map>
#include <string>

#include "common/error.hpp"
#include "io/osim_context.hpp"

namespace musco {

namespace internal {

int OsimContext::body(pugi::xml_node at, const std::string& ref, const std::string& what) const {
  const std::string name = lastPathElement(ref);
  if (name.empty()) xml.fail(at, "<" + what + "> is empty: expected a body");
  const auto it = bodies.find(name);
  if (it == bodies.end())
    xml.fail(at, "<" + what + "> refers to body or frame '" + ref + "', which does not exist");
  return it->second;
}

int OsimContext::coordinate(pugi::xml_node at, const std::string& ref,
                            const std::string& what) const {
  const std::string name = lastPathElement(ref);
  if (name.empty() || name == "Unassigned") return -1;
  const auto it = coordinates.find(name);
  if (it == coordinates.end())
    xml.fail(at, "<" + what + "> refers to coordinate '" + ref + "', which does not exist");
  return it->second;
}

int OsimContext::wrapObject(pugi::xml_node at, const std::string& name) const {
  const auto it = wraps.find(name);
  if (it != wraps.end()) return it->second;
  const auto un = unsupportedWraps.find(name);
  if (un != unsupportedWraps.end())
    xml.fail(
        at, "<wrap_object> refers to wrap object '" + name + "' of unsupported type " + un->second);
  xml.fail(at, "<wrap_object> refers to wrap object '" + name + "', which does not exist");
}

bool OsimContext::enabled(pugi::xml_node element, const char* property4) const {
  if (element.child(property4)) return xml.getBool(element, property4, true);
  return !xml.getBool(element, "isDisabled", false);
}

void OsimContext::skip(pugi::xml_node element, const std::string& where) {
  std::string entry = element.name();
  if (const char* name = element.attribute("name").value(); *name)
    entry += " '" + std::string(name) + "'";
  spec.skipped.push_back(entry + " (" + where + ")");
}

namespace {

/// Display-only and unmodelled Sets: listed by kind, with counts, never read.
void skipSets(OsimContext& ctx, pugi::xml_node model) {
  for (const char* set :
       {"MarkerSet", "ContactGeometrySet", "ControllerSet", "ProbeSet", "ComponentSet"}) {
    const std::vector<pugi::xml_node> objects = objectsOf(model.child(set));
    if (std::string(set) == "MarkerSet" && !objects.empty()) {
      std::string names;
      for (const pugi::xml_node m : objects)
        names += (names.empty() ? "" : ", ") + std::string(m.attribute("name").value());
      ctx.spec.skipped.push_back(std::to_string(objects.size()) + " Marker (MarkerSet): " + names);
      continue;
    }
    for (const pugi::xml_node o : objects) ctx.skip(o, set);
  }
  // Geometry attached to frames, counted by kind.
  std::map<std::string, int> geometry;
  for (const pugi::xpath_node& n :
       model.select_nodes(".//attached_geometry/* | .//GeometrySet/objects/*"))
    ++geometry[n.node().name()];
  std::string kinds;
  for (const auto& [kind, count] : geometry)
    kinds += (kinds.empty() ? "" : ", ") + std::to_string(count) + " " + kind;
  if (!kinds.empty()) ctx.spec.skipped.push_back("display geometry: " + kinds);
}

ModelSpec readModel(const XmlFile& xml) {
  const pugi::xml_node doc = xml.root();
  pugi::xml_node model = std::string(doc.name()) == "Model" ? doc : doc.child("Model");
  if (!model)
    throw InputError(xml.file(), xml.lineOf(doc),
                     "expected an <OpenSimDocument> holding a <Model>, found <" +
                         std::string(doc.name()) + "> without one");
  ModelSpec spec;
  spec.file = xml.file();
  spec.name = model.attribute("name").value();
  spec.documentVersion = doc.attribute("Version").as_int(0);
  OsimContext ctx{xml, spec, {}, {}, {}, {}};
  spec.gravity = xml.getVec3(model, "gravity", spec.gravity);
  readBodies(ctx, model);
  readJoints(ctx, model);
  readConstraints(ctx, model);
  readForces(ctx, model);
  skipSets(ctx, model);
  return spec;
}

}  // namespace
}  // namespace internal

ModelSpec readOsim(const std::string& path) {
  return internal::readModel(internal::XmlFile::load(path));
}

ModelSpec readOsimString(const std::string& xml, const std::string& file) {
  return internal::readModel(internal::XmlFile::fromString(xml, file));
}

}  // namespace musco

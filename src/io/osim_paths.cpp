// GeometryPath: PathPointSet (PathPoint, ConditionalPathPoint, MovingPathPoint) and
// PathWrapSet (PathWrap: wrap_object, method, range) (../shared/docs/opensim-algorithms.md
// §1.1). Property names in both forms: body / socket_parent_frame, coordinate /
// socket_coordinate, x_coordinate / socket_x_coordinate; x_location etc. are functions in
// the 3.x wrapper form in both versions. A MovingPathPoint's <location> is ignored, as OpenSim
// ignores it.
#include <cmath>
#include <string>

#include "io/osim_context.hpp"

namespace musco::internal {

namespace {

/// The 4.x socket `socket_<name>` or else the 3.x property `<name>`; empty when neither.
std::pair<pugi::xml_node, std::string> socketOrProperty(pugi::xml_node p, const std::string& name) {
  if (const pugi::xml_node s = p.child(("socket_" + name).c_str())) return {s, textOf(s)};
  if (const pugi::xml_node s = p.child(name.c_str())) return {s, textOf(s)};
  return {pugi::xml_node(), std::string()};
}

PathPointSpec readPathPoint(const OsimContext& ctx, pugi::xml_node p) {
  const XmlFile& xml = ctx.xml;
  PathPointSpec pt;
  pt.name = p.attribute("name").value();
  const std::string tag = p.name();
  if (tag == "PathPoint") {
    pt.type = PathPointSpec::Type::Fixed;
  } else if (tag == "ConditionalPathPoint") {
    pt.type = PathPointSpec::Type::Conditional;
  } else if (tag == "MovingPathPoint") {
    pt.type = PathPointSpec::Type::Moving;
  } else {
    xml.fail(p, "unknown path point type '" + tag +
                    "' (expected PathPoint, ConditionalPathPoint or MovingPathPoint)");
  }
  const auto [frameNode, frame] = socketOrProperty(p, "parent_frame");
  if (frameNode) {
    pt.body = ctx.body(p, frame, frameNode.name());
  } else if (const pugi::xml_node b = p.child("body")) {
    pt.body = ctx.body(p, textOf(b), "body");
  } else {
    xml.fail(p, "missing <socket_parent_frame> (4.x) or <body> (3.x)");
  }
  if (pt.type != PathPointSpec::Type::Moving) pt.location = xml.getVec3(p, "location", {0, 0, 0});
  if (pt.type == PathPointSpec::Type::Conditional) {
    const auto [cNode, c] = socketOrProperty(p, "coordinate");
    pt.coordinate = cNode ? ctx.coordinate(p, c, cNode.name()) : -1;
    if (const pugi::xml_node r = p.child("range")) {
      const std::vector<double> v = xml.parseDoubles(r, textOf(r));
      if (v.size() != 2)
        xml.fail(r, "expected 2 numbers (min max), found " + std::to_string(v.size()));
      pt.range = {v[0], v[1]};
    }
  }
  if (pt.type == PathPointSpec::Type::Moving) {
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const std::string a = axes[k];
      const auto [cNode, c] = socketOrProperty(p, a + "_coordinate");
      pt.movingCoordinate[k] = cNode ? ctx.coordinate(p, c, cNode.name()) : -1;
      if (std::optional<FunctionSpec> f = readFunctionProperty(xml, p, (a + "_location").c_str()))
        pt.movingFunction[k] = std::move(*f);
    }
    int shared = -1;
    for (int k = 0; k < 3; ++k) {
      const int c = pt.movingCoordinate[k];
      if (c < 0) continue;
      if (shared >= 0 && c != shared)
        xml.fail(p, "x, y and z must move with the same coordinate (OpenSim rejects the model)");
      shared = c;
    }
  }
  return pt;
}

}  // namespace

void readGeometryPath(const OsimContext& ctx, pugi::xml_node path, GeometryPathSpec& out) {
  const XmlFile& xml = ctx.xml;
  for (pugi::xml_node p : objectsOf(path.child("PathPointSet")))
    out.points.push_back(readPathPoint(ctx, p));
  for (pugi::xml_node w : objectsOf(path.child("PathWrapSet"))) {
    if (std::string(w.name()) != "PathWrap") xml.fail(w, "expected a PathWrap");
    PathWrapSpec wrap;
    const pugi::xml_node objNode = w.child("wrap_object");
    if (!objNode) xml.fail(w, "missing <wrap_object>");
    wrap.wrapObject = ctx.wrapObject(w, textOf(objNode));
    wrap.method = xml.getString(w, "method", "hybrid");
    if (wrap.method != "hybrid" && wrap.method != "midpoint" && wrap.method != "axial")
      xml.fail(w.child("method"),
               "unknown wrap method '" + wrap.method + "' (expected hybrid, midpoint or axial)");
    if (const pugi::xml_node r = w.child("range")) {
      const std::vector<double> v = xml.parseDoubles(r, textOf(r));
      if (v.size() != 2) xml.fail(r, "expected 2 integers, found " + std::to_string(v.size()));
      for (double index : v)  // path point indices; a cast of 1e300 to int is undefined
        if (!(std::abs(index) <= 1000000) || index != std::floor(index))
          xml.fail(
              r, "expected 2 integers (path point indices, -1 for all), found '" + textOf(r) + "'");
      wrap.range = {static_cast<int>(v[0]), static_cast<int>(v[1])};
    }
    out.wraps.push_back(wrap);
  }
  if (out.points.size() < 2) xml.fail(path, "a path needs at least 2 points");
}

}  // namespace musco::internal

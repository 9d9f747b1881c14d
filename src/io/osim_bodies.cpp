// Bodies and their wrap objects (../shared/docs/opensim-formats.md §3.1, §3.2).
// 4.x: <Ground name=…> plus BodySet/Body with `inertia` "Ixx Iyy Izz Ixy Ixz Iyz" (about the
// mass center, body frame). 3.x: ground is the BodySet's Body named "ground", inertia as six
// elements inertia_xx … inertia_yz. WrapObjectSet/objects holds WrapCylinder (radius, length),
// WrapSphere (radius), WrapEllipsoid (dimensions), WrapTorus (inner_radius, outer_radius),
// each with xyz_body_rotation, translation, quadrant, active.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "common/log.hpp"
#include "io/osim_context.hpp"
#include "io/osim_inertia.hpp"
#include "io/osim_upgrade_precision.hpp"

namespace musco::internal {

namespace {

void readInertia(const XmlFile& xml, pugi::xml_node b, BodySpec& body) {
  if (const pugi::xml_node in = b.child("inertia")) {
    const std::vector<double> v = xml.parseDoubles(in, textOf(in));
    if (v.size() != 6 && v.size() != 3)
      xml.fail(in,
               "expected 6 numbers (Ixx Iyy Izz Ixy Ixz Iyz), found " + std::to_string(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) body.inertia[i] = v[i];
    return;
  }
  const char* names[6] = {"inertia_xx", "inertia_yy", "inertia_zz",
                          "inertia_xy", "inertia_xz", "inertia_yz"};
  // OpenSim 4 carries these into the 4.x `inertia` at 6 significant digits (see the header).
  for (int i = 0; i < 6; ++i)
    body.inertia[i] = roundAsOpenSimUpgrade(xml.getDouble(b, names[i], 0.0));
}

/// Bounds musco puts on a body's mass (kg) and inertia (kg m^2), as XmlFile::getVec3 does on its
/// mass center and every other vector, and on wrap object sizes (m). Beyond them
/// Simbody's spatial-inertia arithmetic overflows (a 1e290 inertia ends in a Simbody exception),
/// and no body of a musculoskeletal model comes near them: such values are a units mistake.
constexpr double kMaxBodyMagnitude = 1e6;

template <std::size_t N>
void checkMagnitudes(const XmlFile& xml, pugi::xml_node b, const char* property, const char* units,
                     const std::array<double, N>& values) {
  for (double v : values)
    if (!(std::abs(v) <= kMaxBodyMagnitude)) {
      std::string list;
      for (double w : values) list += (list.empty() ? "" : " ") + fmt::format("{:g}", w);
      xml.fail(b, fmt::format("{} {}: expected finite values of magnitude at most {:g} {}",
                              property, list, kMaxBodyMagnitude, units));
    }
}

/// OpenSim's replacement of massless and invalid inertias (io/osim_inertia.hpp), with a
/// warning naming the body, its line and the values used.
void applyOpenSimInertiaRule(const XmlFile& xml, pugi::xml_node b, BodySpec& body) {
  OpenSimInertia used;
  try {
    used = calcOpenSimInertia(body.mass, body.inertia);
  } catch (const std::invalid_argument& e) {
    xml.fail(b, e.what());
  }
  body.inertia = used.inertia;
  if (used.replacement.empty()) return;
  body.inertiaNote = used.replacement;
  warning("{}:{}: Body '{}': {}", xml.file(), xml.lineOf(b), body.name, used.replacement);
}

/// Radii, lengths and semi-axes are positive (a zero one divides by zero in the wrap
/// algorithms) and at most kMaxBodyMagnitude m.
void checkWrapDimensions(const XmlFile& xml, pugi::xml_node w, const WrapObjectSpec& wrap) {
  using Type = WrapObjectSpec::Type;
  std::vector<std::pair<const char*, double>> sizes;
  if (wrap.type == Type::Cylinder) sizes = {{"radius", wrap.radius}, {"length", wrap.length}};
  if (wrap.type == Type::Sphere) sizes = {{"radius", wrap.radius}};
  if (wrap.type == Type::Ellipsoid)
    sizes = {{"dimensions", wrap.dimensions[0]},
             {"dimensions", wrap.dimensions[1]},
             {"dimensions", wrap.dimensions[2]}};
  if (wrap.type == Type::Torus)
    sizes = {{"inner_radius", wrap.innerRadius}, {"outer_radius", wrap.outerRadius}};
  for (const auto& [property, value] : sizes)
    if (!(value > 0 && value <= kMaxBodyMagnitude))
      xml.fail(w, fmt::format("{} {:g}: expected a positive length of at most {:g} m", property,
                              value, kMaxBodyMagnitude));
}

void readWrapObjects(OsimContext& ctx, pugi::xml_node frame, int bodyIndex) {
  const XmlFile& xml = ctx.xml;
  for (pugi::xml_node w : objectsOf(frame.child("WrapObjectSet"))) {
    const std::string tag = w.name();
    WrapObjectSpec wrap;
    wrap.name = w.attribute("name").value();
    wrap.body = bodyIndex;
    if (tag == "WrapCylinder") {
      wrap.type = WrapObjectSpec::Type::Cylinder;
      wrap.radius = xml.getDouble(w, "radius", 1.0);
      wrap.length = xml.getDouble(w, "length", 1.0);
    } else if (tag == "WrapSphere") {
      wrap.type = WrapObjectSpec::Type::Sphere;
      wrap.radius = xml.getDouble(w, "radius", 1.0);
    } else if (tag == "WrapEllipsoid") {
      wrap.type = WrapObjectSpec::Type::Ellipsoid;
      wrap.dimensions = xml.getVec3(w, "dimensions", wrap.dimensions);
    } else if (tag == "WrapTorus") {
      wrap.type = WrapObjectSpec::Type::Torus;
      wrap.innerRadius = xml.getDouble(w, "inner_radius", wrap.innerRadius);
      wrap.outerRadius = xml.getDouble(w, "outer_radius", wrap.outerRadius);
    } else {
      ctx.unsupportedWraps[wrap.name] = tag;
      ctx.skip(w, "WrapObjectSet of " + ctx.spec.bodies[bodyIndex].name);
      continue;
    }
    checkWrapDimensions(xml, w, wrap);
    if (wrap.name.empty()) xml.fail(w, "a wrap object needs a name");
    if (ctx.wraps.count(wrap.name)) xml.fail(w, "duplicate wrap object name '" + wrap.name + "'");
    wrap.xyzBodyRotation = xml.getVec3(w, "xyz_body_rotation", wrap.xyzBodyRotation);
    wrap.translation = xml.getVec3(w, "translation", wrap.translation);
    wrap.active = xml.getBool(w, "active", true);
    std::string quadrant = xml.getString(w, "quadrant", "all");
    if (quadrant.empty() || quadrant == "Unassigned") quadrant = "all";
    static const char* const kQuadrants[] = {"all", "x",  "+x", "-x", "y",
                                             "+y",  "-y", "z",  "+z", "-z"};
    bool known = false;
    for (const char* q : kQuadrants) known = known || quadrant == q;
    if (!known) xml.fail(w, "unknown quadrant '" + quadrant + "' (expected all, ±x, ±y or ±z)");
    wrap.quadrant = quadrant;
    ctx.wraps[wrap.name] = static_cast<int>(ctx.spec.wrapObjects.size());
    ctx.spec.wrapObjects.push_back(wrap);
  }
}

}  // namespace

void readBodies(OsimContext& ctx, pugi::xml_node model) {
  const XmlFile& xml = ctx.xml;
  ModelSpec& spec = ctx.spec;
  const pugi::xml_node ground4 = model.child("Ground");
  BodySpec ground;
  ground.name = ground4 ? ground4.attribute("name").value() : "ground";
  if (ground.name.empty()) ground.name = "ground";
  spec.bodies.assign(1, ground);
  ctx.bodies[ground.name] = 0;
  if (ground4) readWrapObjects(ctx, ground4, 0);

  for (pugi::xml_node b : objectsOf(model.child("BodySet"))) {
    if (std::string(b.name()) != "Body") {
      ctx.skip(b, "BodySet");
      continue;
    }
    const std::string name = b.attribute("name").value();
    if (name.empty()) xml.fail(b, "a body needs a name");
    if (!ground4 && name == ground.name) {  // 3.x ground
      readWrapObjects(ctx, b, 0);
      continue;
    }
    if (ctx.bodies.count(name)) xml.fail(b, "duplicate body name '" + name + "'");
    BodySpec body;
    body.name = name;
    body.mass = xml.requireDouble(b, "mass");
    if (body.mass < 0) xml.fail(b.child("mass"), "mass must not be negative");
    body.massCenter = xml.getVec3(b, "mass_center", body.massCenter);
    readInertia(xml, b, body);
    checkMagnitudes<1>(xml, b, "mass", "kg", {body.mass});
    checkMagnitudes(xml, b, "inertia", "kg m^2", body.inertia);
    applyOpenSimInertiaRule(xml, b, body);
    const int index = static_cast<int>(spec.bodies.size());
    ctx.bodies[name] = index;
    spec.bodies.push_back(body);
    readWrapObjects(ctx, b, index);
  }
}

}  // namespace musco::internal

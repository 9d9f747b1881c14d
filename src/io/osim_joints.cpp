// Joints and coordinates (../shared/docs/opensim-formats.md §3.1, §3.2;
// ../shared/docs/opensim-algorithms.md §4 step 10 for motion types).
//
// 3.x: each Body holds <Joint><XJoint> with parent_body, location_in_parent,
// orientation_in_parent (F in the parent), location, orientation (M in the child) and
// CoordinateSet/objects. 4.x: JointSet/objects/XJoint with socket_parent_frame and
// socket_child_frame naming frames local to the joint (<frames>/PhysicalOffsetFrame with
// socket_parent, translation, orientation) or bodies directly, and <coordinates>.
//
// Tree order: Simbody's MultibodyGraphMaker adds mobilizers level by level from ground
// (level 1: joints whose parent is ground, level 2: joints whose parent is a level-1 body, …),
// scanning the joints in file order within each level; coordinates follow in joint order.
//
// CustomJoint motion type: scan the axes that list the coordinate, rotation1..3 then
// translation1..3; a LinearFunction with slope ±1 sets Rotational/Translational (last wins),
// any other function sets Coupled if nothing is set yet. Coordinates no axis uses are
// OpenSim's "Undefined", recorded as Coupled (both are non-rotational for units and labels).
#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>

#include "common/error.hpp"
#include "io/osim_context.hpp"
#include "io/osim_upgrade_precision.hpp"

namespace musco::internal {

namespace {

using MT = CoordinateSpec::MotionType;

struct RawJoint {
  pugi::xml_node node;
  JointSpec joint;
  std::vector<CoordinateSpec> coords;
  std::array<std::vector<std::string>, 6> axisCoordinates;
  std::array<pugi::xml_node, 6> axisNode;
};

const char* const kAxisNames[6] = {"rotation1",    "rotation2",    "rotation3",
                                   "translation1", "translation2", "translation3"};

bool jointType(const std::string& tag, JointSpec::Type& type) {
  static const std::pair<const char*, JointSpec::Type> kTypes[] = {
      {"CustomJoint", JointSpec::Type::Custom}, {"PinJoint", JointSpec::Type::Pin},
      {"WeldJoint", JointSpec::Type::Weld},     {"UniversalJoint", JointSpec::Type::Universal},
      {"BallJoint", JointSpec::Type::Ball},     {"PlanarJoint", JointSpec::Type::Planar},
      {"SliderJoint", JointSpec::Type::Slider}, {"FreeJoint", JointSpec::Type::Free}};
  for (const auto& [name, t] : kTypes)
    if (tag == name) {
      type = t;
      return true;
    }
  return false;
}

/// Fixed motion types of the non-Custom joints, in coordinate order.
std::vector<MT> fixedMotionTypes(JointSpec::Type type) {
  switch (type) {
    case JointSpec::Type::Pin:
      return {MT::Rotational};
    case JointSpec::Type::Slider:
      return {MT::Translational};
    case JointSpec::Type::Universal:
      return {MT::Rotational, MT::Rotational};
    case JointSpec::Type::Ball:
      return {MT::Rotational, MT::Rotational, MT::Rotational};
    case JointSpec::Type::Planar:
      return {MT::Rotational, MT::Translational, MT::Translational};
    case JointSpec::Type::Free:
      return {MT::Rotational,    MT::Rotational,    MT::Rotational,
              MT::Translational, MT::Translational, MT::Translational};
    default:
      return {};
  }
}

CoordinateSpec readCoordinate(const XmlFile& xml, pugi::xml_node c) {
  CoordinateSpec q;
  q.name = c.attribute("name").value();
  if (q.name.empty()) xml.fail(c, "a coordinate needs a name");
  q.defaultValue = xml.getDouble(c, "default_value", 0.0);
  q.defaultSpeed = xml.getDouble(c, "default_speed_value", 0.0);
  q.range = {-10.0, 10.0};  // OpenSim's Coordinate default range
  if (const pugi::xml_node r = c.child("range")) {
    const std::vector<double> v = xml.parseDoubles(r, textOf(r));
    if (v.size() != 2)
      xml.fail(r, "expected 2 numbers (min max), found " + std::to_string(v.size()));
    if (v[0] > v[1]) xml.fail(r, "range minimum exceeds its maximum");
    q.range = {v[0], v[1]};
  }
  q.clamped = xml.getBool(c, "clamped", false);
  q.locked = xml.getBool(c, "locked", false);
  q.prescribed = xml.getBool(c, "prescribed", false);
  q.prescribedFunction = readFunctionProperty(xml, c, "prescribed_function");
  return q;
}

std::vector<pugi::xml_node> coordinateElements(pugi::xml_node j) {
  std::vector<pugi::xml_node> out;
  if (const pugi::xml_node list4 = j.child("coordinates")) {
    for (pugi::xml_node c : list4.children("Coordinate")) out.push_back(c);
  }
  for (pugi::xml_node c : objectsOf(j.child("CoordinateSet"))) out.push_back(c);
  return out;
}

/// A 4.x joint socket: a frame local to the joint (PhysicalOffsetFrame) or a body.
int resolveFrame(const OsimContext& ctx, pugi::xml_node joint, const char* socket,
                 FrameOffsetSpec& offset) {
  const XmlFile& xml = ctx.xml;
  const pugi::xml_node s = joint.child(socket);
  if (!s) xml.fail(joint, std::string("missing <") + socket + ">");
  const std::string ref = textOf(s);
  const std::string last = lastPathElement(ref);
  if (ref.find("bodyset") == std::string::npos) {
    for (pugi::xml_node f : joint.child("frames").children()) {
      if (f.type() != pugi::node_element || last != f.attribute("name").value()) continue;
      if (std::string(f.name()) != "PhysicalOffsetFrame")
        xml.fail(f, "frame type '" + std::string(f.name()) + "' is not supported");
      const pugi::xml_node parent = f.child("socket_parent");
      if (!parent) xml.fail(f, "missing <socket_parent>");
      const std::string parentRef = textOf(parent);
      for (pugi::xml_node g : joint.child("frames").children())
        if (g != f && lastPathElement(parentRef) == g.attribute("name").value() &&
            parentRef.find("bodyset") == std::string::npos)
          xml.fail(parent, "an offset frame on another offset frame ('" + parentRef +
                               "') is not supported");
      offset.translation = xml.getVec3(f, "translation", {0, 0, 0});
      offset.orientation = xml.getVec3(f, "orientation", {0, 0, 0});
      return ctx.body(f, parentRef, "socket_parent");
    }
  }
  offset = FrameOffsetSpec{};
  return ctx.body(joint, ref, socket);
}

RawJoint readJoint(OsimContext& ctx, pugi::xml_node j, int owningBody) {
  const XmlFile& xml = ctx.xml;
  RawJoint raw;
  raw.node = j;
  JointSpec& joint = raw.joint;
  joint.name = j.attribute("name").value();
  if (joint.name.empty()) xml.fail(j, "a joint needs a name");
  if (!jointType(j.name(), joint.type))
    xml.fail(j, "unknown joint type '" + std::string(j.name()) +
                    "' (expected CustomJoint, PinJoint, WeldJoint, UniversalJoint, BallJoint, "
                    "PlanarJoint, SliderJoint or FreeJoint)");

  if (j.child("parent_body")) {  // 3.x
    if (owningBody < 0) xml.fail(j, "<parent_body> outside a Body");
    joint.parentBody = ctx.body(j, textOf(j.child("parent_body")), "parent_body");
    joint.childBody = owningBody;
    // OpenSim 4 carries these into offset frames at 6 significant digits (see the header).
    const auto upgraded = [&](const char* name) {
      return roundAsOpenSimUpgrade(xml.getVec3(j, name, {0, 0, 0}));
    };
    joint.parentOffset.translation = upgraded("location_in_parent");
    joint.parentOffset.orientation = upgraded("orientation_in_parent");
    joint.childOffset.translation = upgraded("location");
    joint.childOffset.orientation = upgraded("orientation");
    if (xml.getBool(j, "reverse", false))
      xml.fail(j.child("reverse"), "reversed joints (reverse=true) are not supported");
  } else {
    joint.parentBody = resolveFrame(ctx, j, "socket_parent_frame", joint.parentOffset);
    joint.childBody = resolveFrame(ctx, j, "socket_child_frame", joint.childOffset);
  }

  for (pugi::xml_node c : coordinateElements(j)) raw.coords.push_back(readCoordinate(xml, c));

  if (joint.type != JointSpec::Type::Custom) {
    const std::vector<MT> types = fixedMotionTypes(joint.type);
    if (raw.coords.size() > types.size())
      xml.fail(j, "expected " + std::to_string(types.size()) + " coordinates, found " +
                      std::to_string(raw.coords.size()));
    while (raw.coords.size() < types.size()) {  // OpenSim constructs the missing ones
      CoordinateSpec q;
      q.name = joint.name + "_coord_" + std::to_string(raw.coords.size());
      q.range = {-10.0, 10.0};
      raw.coords.push_back(q);
    }
    for (std::size_t i = 0; i < types.size(); ++i) raw.coords[i].motionType = types[i];
    return raw;
  }

  // CustomJoint: SpatialTransform with rotation1..3, translation1..3.
  const pugi::xml_node st = j.child("SpatialTransform");
  for (pugi::xml_node ta : st.children()) {
    if (ta.type() != pugi::node_element || std::string(ta.name()) != "TransformAxis") continue;
    const std::string axisName = ta.attribute("name").value();
    int k = -1;
    for (int i = 0; i < 6; ++i)
      if (axisName == kAxisNames[i]) k = i;
    if (k < 0) xml.fail(ta, "expected a TransformAxis named rotation1..3 or translation1..3");
    raw.axisNode[k] = ta;
  }
  for (int k = 0; k < 6; ++k) {
    TransformAxisSpec& axis = joint.spatialTransform[k];
    axis.axis = {0, 0, 0};
    axis.axis[k % 3] = 1.0;  // OpenSim's default axes: x, y, z for both triples
    axis.function = FunctionSpec{};
    const pugi::xml_node ta = raw.axisNode[k];
    if (!ta) continue;
    raw.axisCoordinates[k] = xml.getNames(ta, "coordinates");
    if (raw.axisCoordinates[k].size() > 1)
      xml.fail(ta, "functions of more than one coordinate are not supported");
    axis.axis = xml.getVec3(ta, "axis", axis.axis);
    if (axis.axis[0] == 0 && axis.axis[1] == 0 && axis.axis[2] == 0)
      xml.fail(ta.child("axis"), "a zero axis has no direction: expected a nonzero vector");
    std::optional<FunctionSpec> f = readFunctionProperty(xml, ta, "function");
    if (f) {
      axis.function = std::move(*f);
    } else if (raw.axisCoordinates[k].size() == 1) {
      axis.function.type = FunctionSpec::Type::Linear;
      axis.function.coefficients = {1.0, 0.0};
    }
    for (const std::string& name : raw.axisCoordinates[k]) {
      const bool listed = std::any_of(raw.coords.begin(), raw.coords.end(),
                                      [&](const CoordinateSpec& q) { return q.name == name; });
      if (!listed) {  // OpenSim constructs coordinates the joint does not list
        CoordinateSpec q;
        q.name = name;
        q.range = {-10.0, 10.0};
        raw.coords.push_back(q);
      }
    }
  }
  for (CoordinateSpec& q : raw.coords) {
    bool set = false;
    MT type = MT::Coupled;
    for (int k = 0; k < 6; ++k) {
      const std::vector<std::string>& names = raw.axisCoordinates[k];
      if (std::find(names.begin(), names.end(), q.name) == names.end()) continue;
      const FunctionSpec& f = joint.spatialTransform[k].function;
      if (f.type == FunctionSpec::Type::Linear && std::abs(f.coefficients[0]) == 1.0) {
        type = k < 3 ? MT::Rotational : MT::Translational;
        set = true;
      } else if (!set) {
        type = MT::Coupled;
        set = true;
      }
    }
    q.motionType = type;
  }
  return raw;
}

/// Why `raw[j]` is not reachable from ground: a cycle or a parent body without a joint.
[[noreturn]] void failUnreachable(const OsimContext& ctx, const std::vector<RawJoint>& raw,
                                  const std::vector<int>& jointOfChild, int j) {
  std::set<int> seen{raw[j].joint.childBody};
  int body = raw[j].joint.parentBody;
  while (body != 0) {
    if (seen.count(body))
      ctx.xml.fail(raw[j].node,
                   "the joints form a cycle through body '" + ctx.spec.bodies[body].name + "'");
    seen.insert(body);
    if (jointOfChild[body] < 0)
      ctx.xml.fail(raw[j].node, "its parent chain ends at body '" + ctx.spec.bodies[body].name +
                                    "', which no joint connects to ground");
    body = raw[jointOfChild[body]].joint.parentBody;
  }
  ctx.xml.fail(raw[j].node, "not connected to ground");
}

}  // namespace

void readJoints(OsimContext& ctx, pugi::xml_node model) {
  ModelSpec& spec = ctx.spec;
  const XmlFile& xml = ctx.xml;
  std::vector<RawJoint> raw;
  for (pugi::xml_node j : objectsOf(model.child("JointSet"))) raw.push_back(readJoint(ctx, j, -1));
  for (pugi::xml_node b : objectsOf(model.child("BodySet"))) {
    const auto it = ctx.bodies.find(b.attribute("name").value());
    if (it == ctx.bodies.end()) continue;
    for (pugi::xml_node j : b.child("Joint").children())
      if (j.type() == pugi::node_element) raw.push_back(readJoint(ctx, j, it->second));
  }

  const int nBodies = static_cast<int>(spec.bodies.size());
  std::vector<int> jointOfChild(nBodies, -1);
  for (int j = 0; j < static_cast<int>(raw.size()); ++j) {
    const JointSpec& joint = raw[j].joint;
    if (joint.childBody == 0) xml.fail(raw[j].node, "ground cannot be the child of a joint");
    if (joint.childBody == joint.parentBody)
      xml.fail(raw[j].node, "the parent and child are the same body");
    const int other = jointOfChild[joint.childBody];
    if (other >= 0)
      xml.fail(raw[j].node, "body '" + spec.bodies[joint.childBody].name +
                                "' already has a parent joint '" + raw[other].joint.name +
                                "' (line " + std::to_string(xml.lineOf(raw[other].node)) +
                                "); closed loops are not supported");
    jointOfChild[joint.childBody] = j;
  }

  // MultibodyGraphMaker order: level by level, file order within a level.
  std::vector<int> level(nBodies, -1);
  level[0] = 0;
  std::vector<int> order;
  std::vector<bool> placed(raw.size(), false);
  for (int lv = 1; order.size() < raw.size(); ++lv) {
    bool added = false;
    for (std::size_t j = 0; j < raw.size(); ++j) {
      if (placed[j] || level[raw[j].joint.parentBody] != lv - 1) continue;
      placed[j] = true;
      level[raw[j].joint.childBody] = lv;
      order.push_back(static_cast<int>(j));
      added = true;
    }
    if (!added) break;
  }
  for (std::size_t j = 0; j < raw.size(); ++j)
    if (!placed[j]) failUnreachable(ctx, raw, jointOfChild, static_cast<int>(j));
  for (int b = 1; b < nBodies; ++b)
    if (jointOfChild[b] < 0)
      throw InputError(xml.file(), "Body '" + spec.bodies[b].name + "'",
                       "no joint connects this body to the model");

  std::map<std::string, std::string> jointNames;
  for (int j : order) {
    RawJoint& r = raw[j];
    if (!jointNames.emplace(r.joint.name, r.joint.name).second)
      xml.fail(r.node, "duplicate joint name '" + r.joint.name + "'");
    const int jointIndex = static_cast<int>(spec.joints.size());
    for (CoordinateSpec& q : r.coords) {
      if (ctx.coordinates.count(q.name))
        xml.fail(r.node, "duplicate coordinate name '" + q.name + "'");
      q.joint = jointIndex;
      const int qi = static_cast<int>(spec.coordinates.size());
      ctx.coordinates[q.name] = qi;
      r.joint.coordinates.push_back(qi);
      spec.coordinates.push_back(q);
    }
    for (int k = 0; k < 6; ++k)
      for (const std::string& name : r.axisCoordinates[k])
        r.joint.spatialTransform[k].coordinates.push_back(ctx.coordinates.at(name));
    spec.joints.push_back(r.joint);
  }
}

}  // namespace musco::internal

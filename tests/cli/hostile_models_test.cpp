// Hostile models given to `musco id`, `geometry` and `inverse` with the tiny model's kinematics
// (hostile_case.hpp): empty, binary, truncated XML, deep nesting, entity expansion, unphysical
// bodies, degenerate muscles, broken joint trees and duplicate names.
#include <string>

#include "hostile_case.hpp"
#include "hostile_inputs.hpp"

namespace musco::test {
namespace {

const std::string kInputs = " --model {dir}/model.osim --kinematics {dir}/q.sto";
const std::string kId = "id" + kInputs + " --output {dir}/out.sto";
const std::string kGeometry = "geometry" + kInputs + " --output {dir}/out.sto";
const std::string kInverse =
    "inverse" + kInputs + kHostileInverseOptions + " --output {dir}/out.sto";

HostileCase modelCase(std::string name, std::string model, const std::string& command, bool line,
                      std::vector<std::string> mentions) {
  return {std::move(name),
          {{"model.osim", std::move(model)}, {"q.sto", hostileKinematics()}},
          command,
          "{dir}/model.osim",
          line,
          std::move(mentions)};
}

std::string nested(const std::string& open, const std::string& close, int depth) {
  std::string text;
  text.reserve((open.size() + close.size()) * depth);
  for (int k = 0; k < depth; ++k) text += open;
  for (int k = 0; k < depth; ++k) text += close;
  return text;
}

std::string billionLaughs() {
  std::string dtd = "<!DOCTYPE OpenSimDocument [\n<!ENTITY lol \"lol\">\n";
  for (int k = 1; k <= 9; ++k) {
    dtd += "<!ENTITY lol" + std::to_string(k) + " \"";
    for (int r = 0; r < 10; ++r) dtd += k == 1 ? "&lol;" : "&lol" + std::to_string(k - 1) + ";";
    dtd += "\">\n";
  }
  dtd += "]>\n";
  const std::string model = replaced(kHostileModel, "<mass>2</mass>", "<mass>&lol9;</mass>");
  return replaced(model, "<OpenSimDocument", dtd + "<OpenSimDocument");
}

std::string externalEntity() {
  const std::string model = replaced(kHostileModel, "<mass>2</mass>", "<mass>&xxe;</mass>");
  return replaced(model, "<OpenSimDocument",
                  "<!DOCTYPE OpenSimDocument [<!ENTITY xxe SYSTEM \"file:///etc/passwd\">]>\n"
                  "<OpenSimDocument");
}

const char* const kBodyB = "<mass>2</mass>\n        <inertia>1 1 1 0 0 0</inertia>";

std::string bodyB(const std::string& mass, const std::string& massCenter,
                  const std::string& inertia) {
  return replaced(kHostileModel, kBodyB,
                  "<mass>" + mass + "</mass>\n        <mass_center>" + massCenter +
                      "</mass_center>\n        <inertia>" + inertia + "</inertia>");
}

/// The muscle's three path points all at the origin of body b: a path of length zero.
std::string zeroLengthMuscle() {
  std::string model = replaced(kHostileModel,
                               "<socket_parent_frame>/bodyset/a</socket_parent_frame>\n            "
                               "    <location>0 0.2 0</location>",
                               "<socket_parent_frame>/bodyset/b</socket_parent_frame>\n            "
                               "    <location>0 0 0</location>");
  model = replaced(model,
                   "<PathWrap name=\"pathwrap\">\n                <wrap_object>cyl</wrap_object>\n "
                   "             </PathWrap>",
                   "");
  return replaced(model,
                  "<ConditionalPathPoint name=\"p2\">\n                "
                  "<socket_parent_frame>/bodyset/a</socket_parent_frame>",
                  "<ConditionalPathPoint name=\"p2\">\n                "
                  "<socket_parent_frame>/bodyset/b</socket_parent_frame>");
}

std::vector<HostileCase> modelCases() {
  const std::string model = kHostileModel;
  const std::string muscleEnd = "<max_isometric_force>500</max_isometric_force>";
  return {
      modelCase("Empty", "", kId, true, {"malformed XML"}),
      modelCase("BinaryGarbage", "<\x01\xff\xfe\x80garbage\x00\x9c", kId, true, {"malformed XML"}),
      modelCase("NotAModel", "<OpenSimDocument><Storage/></OpenSimDocument>", kId, true,
                {"holding a <Model>"}),
      modelCase("CutInBodySet", modelCutAt("<Body name=\"b\">"), kId, true, {"malformed XML"}),
      modelCase("CutInsideTag", modelCutAt("name=\"j2\">") + "name=\"j", kId, true,
                {"malformed XML"}),
      modelCase("CutInForceSet", modelCutAt("</ForceSet>"), kId, true, {"malformed XML"}),
      modelCase("CutAfterModel", modelCutAt("</OpenSimDocument>"), kId, true, {"malformed XML"}),
      modelCase(
          "DeeplyNestedXml",
          replaced(model, "<mass>2</mass>", "<mass>" + nested("<x>", "</x>", 200000) + "</mass>"),
          kId, true, {"<mass>", "expected a number"}),
      modelCase("DeeplyNestedFunctions",
                replaced(model,
                         "<PolynomialFunction name=\"function\">\n              "
                         "<coefficients>0.5 0 0.1</coefficients>\n            "
                         "</PolynomialFunction>",
                         "<MultiplierFunction name=\"function\">" +
                             nested("<function><MultiplierFunction>",
                                    "</MultiplierFunction></function>", 100000) +
                             "</MultiplierFunction>"),
                kId, true, {"MultiplierFunction", "nested"}),
      modelCase("EntityExpansion", billionLaughs(), kId, true, {"<mass>", "&lol9;"}),
      modelCase("ExternalEntity", externalEntity(), kId, true, {"<mass>", "&xxe;"}),
      modelCase("NegativeMass", replaced(model, "<mass>2</mass>", "<mass>-2</mass>"), kId, true,
                {"<mass>", "negative"}),
      modelCase("NaNMass", replaced(model, "<mass>2</mass>", "<mass>nan</mass>"), kId, true,
                {"<mass>", "nan"}),
      modelCase("InfiniteMass", replaced(model, "<mass>2</mass>", "<mass>inf</mass>"), kId, true,
                {"Body name='b'", "mass"}),
      modelCase("HugeMass", bodyB("1e290", "0 0 0", "1 1 1 0 0 0"), kId, true,
                {"Body name='b'", "mass"}),
      modelCase("HugeMassCenter", bodyB("2", "0 1e290 0", "1 1 1 0 0 0"), kId, true,
                {"<mass_center>", "1e6", "mass_center"}),
      modelCase("NaNInertia", bodyB("2", "0 0 0", "1 nan 1 0 0 0"), kId, true,
                {"<inertia>", "nan"}),
      modelCase("HugeInertia", bodyB("2", "0 0 0", "1e290 1e290 1e290 0 0 0"), kId, true,
                {"Body name='b'", "inertia"}),
      modelCase("NaNLocation",
                replaced(model, "<location>0 0.2 0</location>", "<location>0 nan 0</location>"),
                kGeometry, true, {"<location>", "nan"}),
      modelCase("ZeroAxis", replaced(model, "<axis>0 0 1</axis>", "<axis>0 0 0</axis>"), kId, true,
                {"<axis>", "zero"}),
      modelCase("RepeatedSplineKnots", replaced(model, "<x>-1 0 1</x>", "<x>-1 0 0</x>"), kId, true,
                {"<SimmSpline>", "increasing"}),
      modelCase("ZeroLengthMuscle", zeroLengthMuscle(), kInverse, false,
                {"muscle 'm'", "spans no prescribed coordinate"}),
      modelCase("ZeroForceMuscle",
                replaced(model, muscleEnd, "<max_isometric_force>0</max_isometric_force>"),
                kInverse, true, {"name='m'", "max_isometric_force"}),
      modelCase(
          "TendonLongerThanPath",
          replaced(model, muscleEnd, muscleEnd + "<tendon_slack_length>5</tendon_slack_length>"),
          kInverse, false, {"muscle 'm'", "tendon_slack_length"}),
      modelCase("CyclicJoints",
                replaced(model, "<socket_parent_frame>/ground</socket_parent_frame>",
                         "<socket_parent_frame>/bodyset/b</socket_parent_frame>"),
                kId, true, {"cycle"}),
      modelCase("DisconnectedBody",
                replaced(model, "</objects>\n  </BodySet>",
                         "<Body name=\"c\"><mass>1</mass></Body>\n</objects>\n  </BodySet>"),
                kId, false, {"Body 'c'", "no joint"}),
      modelCase("DuplicateBody", replaced(model, "<Body name=\"b\">", "<Body name=\"a\">"), kId,
                true, {"duplicate body name 'a'"}),
      modelCase("DuplicateJoint",
                replaced(model, "<CustomJoint name=\"j2\">", "<CustomJoint name=\"j1\">"), kId,
                true, {"duplicate joint name 'j1'"}),
      modelCase("DuplicateCoordinate",
                replaced(model, "<Coordinate name=\"q3\" />", "<Coordinate name=\"q2\" />"), kId,
                true, {"q2"}),
      modelCase(
          "DuplicateForce",
          replaced(model, "<CoordinateActuator name=\"act1\">", "<CoordinateActuator name=\"m\">"),
          kId, true, {"duplicate", "'m'"}),
      modelCase(
          "MissingWrapObject",
          replaced(model, "<wrap_object>cyl</wrap_object>", "<wrap_object>nope</wrap_object>"), kId,
          true, {"'nope'"}),
      modelCase(
          "PathPointOnMissingBody",
          replaced(
              model,
              "<socket_parent_frame>/bodyset/b</socket_parent_frame>\n              </PathPoint>",
              "<socket_parent_frame>/bodyset/zz</socket_parent_frame>\n              </PathPoint>"),
          kId, true, {"'/bodyset/zz'"}),
      modelCase("PathWrapRangeHuge",
                replaced(model, "<wrap_object>cyl</wrap_object>",
                         "<wrap_object>cyl</wrap_object><range>1e300 2</range>"),
                kId, true, {"<range>", "integers"}),
      modelCase("GcvSplineHalfOrderHuge",
                replaced(replaced(model, "<SimmSpline>",
                                  "<GCVSpline><half_order>1073741824</half_order>"),
                         "</SimmSpline>", "</GCVSpline>"),
                kId, true, {"<half_order>", "integer"}),
      modelCase("WrapRadiusZero", replaced(model, "<radius>0.05</radius>", "<radius>0</radius>"),
                kId, true, {"<WrapCylinder name='cyl'>", "radius 0"}),
      modelCase("WrapRadiusHuge",
                replaced(model, "<radius>0.05</radius>", "<radius>1e300</radius>"), kId, true,
                {"<WrapCylinder name='cyl'>", "radius 1e+300"}),
      modelCase("PathPointFarAway",
                replaced(model, "<location>0 0.2 0</location>", "<location>0 1e300 0</location>"),
                kId, true, {"<location>", "1e6"}),
      modelCase(
          "PennationAtRightAngle",
          replaced(model, muscleEnd,
                   muscleEnd + "<pennation_angle_at_optimal>1.6</pennation_angle_at_optimal>"),
          kInverse, false, {"muscle 'm'", "pennation_angle_at_optimal"}),
      modelCase("OptimalFiberLengthTiny",
                replaced(model, muscleEnd,
                         muscleEnd + "<optimal_fiber_length>1e-300</optimal_fiber_length>"),
                kInverse, false, {"muscle 'm'", "optimal_fiber_length"}),
      modelCase("MaxIsometricForceHuge",
                replaced(model, muscleEnd, "<max_isometric_force>1e300</max_isometric_force>"),
                kInverse, false, {"muscle 'm'", "max_isometric_force"}),
      modelCase("ReversedRange", replaced(model, "<range>-1 1</range>", "<range>1 -1</range>"), kId,
                true, {"<range>"}),
  };
}

INSTANTIATE_TEST_SUITE_P(Models, Hostile, testing::ValuesIn(modelCases()), hostileName);

}  // namespace
}  // namespace musco::test

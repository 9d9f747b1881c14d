// Bad .osim input: each error names the file, the line and the element, and says what was
// expected. Every case is the tiny model with one piece broken.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"
#include "osim_tiny_model.hpp"

namespace musco {
namespace {

using test::lineOfText;
using test::tinyWith;

/// Reads `xml` from a temp file and returns the InputError message ("" if none was thrown).
std::string errorOf(const std::string& name, const std::string& xml) {
  const std::string path = test::writeTemp(name, xml);
  try {
    readOsim(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Expects "<path>:<line of needle>: " and `message` in the error of `xml`.
void expectError(const std::string& name, const std::string& xml, const std::string& lineNeedle,
                 const std::string& message) {
  const std::string what = errorOf(name, xml);
  const std::string path = test::writeTemp(name, xml);
  const std::string prefix = path + ":" + std::to_string(lineOfText(xml, lineNeedle)) + ": ";
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << what << "\n  expected prefix " << prefix;
  EXPECT_NE(what.find(message), std::string::npos) << what << "\n  expected " << message;
}

TEST(OsimErrors, TinyModelIsValid) {
  const ModelSpec spec = readOsim(test::writeTemp("valid.osim", test::kTinyModel));
  EXPECT_EQ(spec.bodies.size(), 3u);
  EXPECT_EQ(spec.coordinates.size(), 3u);
  EXPECT_EQ(spec.muscles.size(), 1u);
}

TEST(OsimErrors, MalformedXml) {
  const std::string xml = tinyWith("</Body>\n      <Body name=\"b\">", "\n      <Body name=\"b\">");
  const std::string what = errorOf("malformed.osim", xml);
  EXPECT_NE(what.find("malformed XML: "), std::string::npos) << what;
  EXPECT_NE(what.find(".osim:"), std::string::npos) << what;  // a line number follows the file
}

TEST(OsimErrors, MalformedXmlLine) {
  const std::string xml = tinyWith("<mass>2</mass>", "<mass>2</mas>");
  expectError("mismatch.osim", xml, "<mass>2</mas>", "malformed XML: Start-end tags mismatch");
}

TEST(OsimErrors, MissingFile) {
  try {
    readOsim("/nonexistent/dir/model.osim");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/dir/model.osim: cannot open the file for reading");
  }
}

TEST(OsimErrors, NoModelElement) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"40000\">\n"
      "  <ForceSet />\n</OpenSimDocument>\n";
  expectError("nomodel.osim", xml, "<OpenSimDocument", "holding a <Model>");
}

TEST(OsimErrors, UnknownJointType) {
  std::string xml = tinyWith("<PinJoint name=\"j1\">", "<GimbalJoint name=\"j1\">");
  xml.replace(xml.find("</PinJoint>"), 11, "</GimbalJoint>");
  expectError("joint.osim", xml, "<GimbalJoint",
              "<GimbalJoint name='j1'>: unknown joint type 'GimbalJoint'");
}

TEST(OsimErrors, UnknownFunctionTypeInTransformAxis) {
  std::string xml =
      tinyWith("<LinearFunction name=\"function\">", "<StepFunction name=\"function\">");
  xml.replace(xml.find("</LinearFunction>"), 17, "</StepFunction>");
  expectError("function.osim", xml, "<StepFunction", "unknown function type 'StepFunction'");
}

TEST(OsimErrors, DanglingBodyInOffsetFrame) {
  const std::string xml = tinyWith("<socket_parent>/bodyset/a</socket_parent>",
                                   "<socket_parent>/bodyset/zz</socket_parent>");
  expectError("body.osim", xml, "<PhysicalOffsetFrame",
              "<PhysicalOffsetFrame name='a_offset'>: <socket_parent> refers to body or frame "
              "'/bodyset/zz', which does not exist");
}

TEST(OsimErrors, DanglingJointFrame) {
  const std::string xml = tinyWith("<socket_child_frame>a_offset</socket_child_frame>",
                                   "<socket_child_frame>nosuch_offset</socket_child_frame>");
  expectError("frame.osim", xml, "<PinJoint",
              "<PinJoint name='j1'>: <socket_child_frame> refers to body or frame 'nosuch_offset'");
}

TEST(OsimErrors, DanglingCoordinateInPathPoint) {
  const std::string xml = tinyWith("/jointset/j1/q1", "/jointset/j1/q9");
  expectError("coord.osim", xml, "<ConditionalPathPoint",
              "<ConditionalPathPoint name='p2'>: <socket_coordinate> refers to coordinate "
              "'/jointset/j1/q9', which does not exist");
}

TEST(OsimErrors, DanglingCoordinateInCoupler) {
  const std::string xml =
      tinyWith("<dependent_coordinate_name>q3", "<dependent_coordinate_name>q7");
  expectError("coupler.osim", xml, "<CoordinateCouplerConstraint",
              "<dependent_coordinate_name> refers to coordinate 'q7'");
}

TEST(OsimErrors, DanglingWrapObject) {
  const std::string xml =
      tinyWith("<wrap_object>cyl</wrap_object>", "<wrap_object>nocyl</wrap_object>");
  expectError("wrap.osim", xml, "<PathWrap ",
              "<PathWrap name='pathwrap'>: <wrap_object> refers to wrap object 'nocyl', which "
              "does not exist");
}

TEST(OsimErrors, DanglingActuatorCoordinate) {
  const std::string xml = tinyWith("<coordinate>q1</coordinate>", "<coordinate>qq</coordinate>");
  expectError("act.osim", xml, "<CoordinateActuator",
              "<CoordinateActuator name='act1'>: <coordinate> refers to coordinate 'qq'");
}

TEST(OsimErrors, BodyWithTwoParentJoints) {
  const std::string xml = tinyWith("<CustomJoint name=\"j2\">",
                                   "<WeldJoint name=\"j3\">\n"
                                   "        <socket_parent_frame>/ground</socket_parent_frame>\n"
                                   "        <socket_child_frame>/bodyset/b</socket_child_frame>\n"
                                   "      </WeldJoint>\n"
                                   "      <CustomJoint name=\"j2\">");
  expectError("twoparents.osim", xml, "<CustomJoint name=\"j2\">",
              "<CustomJoint name='j2'>: body 'b' already has a parent joint 'j3' (line " +
                  std::to_string(lineOfText(xml, "<WeldJoint")) + ")");
}

TEST(OsimErrors, JointCycle) {
  std::string xml = tinyWith("<socket_parent_frame>/ground</socket_parent_frame>",
                             "<socket_parent_frame>/bodyset/b</socket_parent_frame>");
  expectError("cycle.osim", xml, "<PinJoint", "<PinJoint name='j1'>: the joints form a cycle");
}

TEST(OsimErrors, BodyWithoutJoint) {
  const std::string xml = tinyWith("<Body name=\"b\">",
                                   "<Body name=\"c\">\n        <mass>1</mass>\n"
                                   "      </Body>\n      <Body name=\"b\">");
  EXPECT_NE(errorOf("nojoint.osim", xml).find("Body 'c': no joint connects this body to the model"),
            std::string::npos);
}

TEST(OsimErrors, NonNumericMass) {
  const std::string xml = tinyWith("<mass>2</mass>", "<mass>heavy</mass>");
  expectError("mass.osim", xml, "<mass>heavy", "<mass>: expected a number, found 'heavy'");
}

TEST(OsimErrors, MissingMass) {
  const std::string xml = tinyWith("<mass>2</mass>", "");
  expectError("nomass.osim", xml, "<Body name=\"b\">", "<Body name='b'>: missing required <mass>");
}

TEST(OsimErrors, BadVectorLength) {
  const std::string xml =
      tinyWith("<translation>0 0.1 0</translation>", "<translation>0 0.1</translation>");
  expectError("vec.osim", xml, "<translation>", "<translation>: expected 3 numbers, found 2");
}

TEST(OsimErrors, PartialOptionalCurveTriple) {
  const std::string xml = tinyWith("<max_isometric_force>500</max_isometric_force>",
                                   "<max_isometric_force>500</max_isometric_force>\n"
                                   "        <TendonForceLengthCurve name=\"t\">\n"
                                   "          <curviness>0.5</curviness>\n"
                                   "        </TendonForceLengthCurve>");
  expectError("triple.osim", xml, "<TendonForceLengthCurve",
              "expected all or none of stiffness_at_one_norm_force, norm_force_at_toe_end and "
              "curviness");
}

TEST(OsimErrors, SplineKnotMismatch) {
  const std::string xml = tinyWith("<y>-2 0 2</y>", "<y>-2 0</y>");
  expectError("knots.osim", xml, "<SimmSpline>",
              "<SimmSpline>: expected as many <y> values as <x> values, found 3 x and 2 y");
}

TEST(OsimErrors, BadBoolean) {
  const std::string xml =
      tinyWith("<range>-1 1</range>", "<range>-1 1</range>\n<locked>maybe</locked>");
  expectError("bool.osim", xml, "<locked>", "<locked>: expected true or false, found 'maybe'");
}

}  // namespace
}  // namespace musco

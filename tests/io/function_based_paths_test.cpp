// FunctionBasedPaths read inside a model's muscle and from a FunctionBasedPathSet file; bad
// input names the file, the line and the element, and says what was expected.
#include "io/function_based_paths.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "io/model_summary.hpp"
#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"
#include "osim_tiny_model.hpp"

namespace musco {
namespace {

using test::lineOfText;

/// A FunctionBasedPath element; `coefficients` of a polynomial in q2 then q1 (dimension 2).
std::string pathElement(const std::string& name, const std::string& coordinates,
                        const std::string& coefficients, int dimension = 2, int order = 2) {
  return "<FunctionBasedPath name=\"" + name + "\">\n<coordinate_paths>" + coordinates +
         "</coordinate_paths>\n<length_function>\n<MultivariatePolynomialFunction>\n"
         "<coefficients>" +
         coefficients + "</coefficients>\n<dimension>" + std::to_string(dimension) +
         "</dimension>\n<order>" + std::to_string(order) +
         "</order>\n</MultivariatePolynomialFunction>\n</length_function>\n</FunctionBasedPath>\n";
}

std::string setFile(const std::string& paths) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40600\">\n"
         "<Set_FunctionBasedPath_>\n<objects>\n" +
         paths + "</objects>\n</Set_FunctionBasedPath_>\n</OpenSimDocument>\n";
}

const std::string kGood =
    pathElement("/forceset/m", "/jointset/j2/q2 /jointset/j1/q1", "0.3 0.1 0 -0.2 0.05 0.01");

/// The InputError message of applying `xml` as a set file to the tiny model.
std::string setError(const std::string& xml) {
  ModelSpec spec = test::tinyModel();
  try {
    applyFunctionBasedPathSetString(xml, "paths.xml", spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expectSetError(const std::string& xml, const std::string& lineNeedle,
                    const std::string& message) {
  const std::string what = setError(xml);
  const std::string prefix = "paths.xml:" + std::to_string(lineOfText(xml, lineNeedle)) + ": ";
  EXPECT_EQ(what.rfind(prefix, 0), 0u) << what << "\n  expected prefix " << prefix;
  EXPECT_NE(what.find(message), std::string::npos) << what << "\n  expected " << message;
}

TEST(FunctionBasedPaths, SetReplacesTheNamedMuscle) {
  ModelSpec spec = test::tinyModel();
  ASSERT_FALSE(spec.muscles[0].path.points.empty());
  EXPECT_EQ(applyFunctionBasedPathSetString(setFile(kGood), "paths.xml", spec), 1);
  const MuscleSpec& m = spec.muscles[0];
  ASSERT_TRUE(m.functionBasedPath.has_value());
  EXPECT_TRUE(m.path.points.empty());
  const FunctionBasedPathSpec& f = *m.functionBasedPath;
  EXPECT_EQ(f.coordinates, (std::vector<int>{test::indexOf(spec.coordinates, "q2"),
                                             test::indexOf(spec.coordinates, "q1")}));
  EXPECT_EQ(f.length.dimension, 2);
  EXPECT_EQ(f.length.order, 2);
  EXPECT_EQ(f.length.coefficients, (std::vector<double>{0.3, 0.1, 0, -0.2, 0.05, 0.01}));
  EXPECT_EQ(f.origin, "paths.xml:5");
  std::ostringstream summary;
  printModelSummary(spec, summary);
  EXPECT_NE(summary.str().find("FunctionBasedPath: polynomial of order 2 in q2, q1"),
            std::string::npos)
      << summary.str();
}

TEST(FunctionBasedPaths, InsideAMuscle) {
  const std::string geometry = "<GeometryPath name=\"path\">";
  std::string xml = test::kTinyModel;
  const std::size_t b = xml.find(geometry), e = xml.find("</GeometryPath>") + 15;
  xml.replace(b, e - b, pathElement("path", "q1 q2", "1 2 3 4 5 6"));
  const ModelSpec spec = readOsimString(xml, "inline.osim");
  ASSERT_TRUE(spec.muscles[0].functionBasedPath.has_value());
  EXPECT_EQ(spec.muscles[0].functionBasedPath->coordinates, (std::vector<int>{0, 1}));
  EXPECT_EQ(spec.muscles[0].maxIsometricForce, 500);
  EXPECT_EQ(spec.muscles[0].functionBasedPath->origin,
            "inline.osim:" + std::to_string(lineOfText(xml, "<FunctionBasedPath")));
}

TEST(FunctionBasedPaths, UnknownMuscle) {
  const std::string xml = setFile(pathElement("/forceset/nope", "q1 q2", "1 2 3 4 5 6"));
  expectSetError(xml, "<FunctionBasedPath", "names force '/forceset/nope', but model");
}

TEST(FunctionBasedPaths, UnknownCoordinate) {
  const std::string xml = setFile(pathElement("/forceset/m", "q1 /jointset/j2/qx", "1 2 3 4 5 6"));
  expectSetError(xml, "<coordinate_paths>",
                 "<coordinate_paths>: coordinate path '/jointset/j2/qx': the model has no "
                 "coordinate 'qx'");
}

TEST(FunctionBasedPaths, CoordinateOfAnotherJoint) {
  const std::string xml = setFile(pathElement("/forceset/m", "/jointset/j2/q1 q2", "1 2 3 4 5 6"));
  expectSetError(xml, "<coordinate_paths>", "coordinate 'q1' belongs to joint 'j1'");
}

TEST(FunctionBasedPaths, WrongCoefficientCount) {
  const std::string xml = setFile(pathElement("/forceset/m", "q1 q2", "1 2 3 4 5"));
  expectSetError(xml, "<coefficients>",
                 "<coefficients>: a polynomial of dimension 2 and order 2 has C(4, 2) = 6 "
                 "coefficients, found 5");
}

TEST(FunctionBasedPaths, CoordinatesDoNotMatchTheDimension) {
  const std::string xml = setFile(pathElement("/forceset/m", "q1", "1 2 3 4 5 6"));
  expectSetError(xml, "<coordinate_paths>",
                 "1 coordinate paths for a polynomial of dimension 2 (expected one per "
                 "dimension)");
}

TEST(FunctionBasedPaths, OtherLengthFunction) {
  std::string xml = setFile(kGood);
  const std::string from = "<MultivariatePolynomialFunction>";
  xml.replace(xml.find(from), from.size(), "<LinearFunction>");
  const std::string to = "</MultivariatePolynomialFunction>";
  xml.replace(xml.find(to), to.size(), "</LinearFunction>");
  expectSetError(xml, "<LinearFunction>",
                 "expected a MultivariatePolynomialFunction as length_function");
}

/// kGood with `extra` inserted before its <length_function>.
std::string withFunctions(const std::string& extra) {
  std::string xml = setFile(kGood);
  xml.insert(xml.find("<length_function>"), extra);
  return xml;
}

std::string polynomialElement(int dimension, int order, const std::string& coefficients) {
  return "<MultivariatePolynomialFunction><coefficients>" + coefficients +
         "</coefficients><dimension>" + std::to_string(dimension) + "</dimension><order>" +
         std::to_string(order) + "</order></MultivariatePolynomialFunction>\n";
}

TEST(FunctionBasedPaths, MomentArmAndSpeedFunctions) {
  ModelSpec spec = test::tinyModel();
  const std::string xml =
      withFunctions("<moment_arm_functions>\n" + polynomialElement(2, 1, "0.01 0 0.002") +
                    polynomialElement(2, 0, "-0.03") + "</moment_arm_functions>\n" +
                    "<lengthening_speed_function>\n" + polynomialElement(4, 1, "0 0.5 0.25 0 0") +
                    "</lengthening_speed_function>\n");
  applyFunctionBasedPathSetString(xml, "paths.xml", spec);
  const FunctionBasedPathSpec& f = *spec.muscles[0].functionBasedPath;
  ASSERT_EQ(f.momentArms.size(), 2u);
  EXPECT_EQ(f.momentArms[1].coefficients, (std::vector<double>{-0.03}));
  ASSERT_TRUE(f.lengtheningSpeed.has_value());
  EXPECT_EQ(f.lengtheningSpeed->dimension, 4);
  // Written and read back unchanged.
  ModelSpec again = test::tinyModel();
  applyFunctionBasedPathSetString(formatFunctionBasedPathSet(spec), "again.xml", again);
  const FunctionBasedPathSpec& g = *again.muscles[0].functionBasedPath;
  EXPECT_EQ(g.momentArms[0].coefficients, f.momentArms[0].coefficients);
  EXPECT_EQ(g.lengtheningSpeed->coefficients, f.lengtheningSpeed->coefficients);
  EXPECT_EQ(g.length.coefficients, f.length.coefficients);
}

TEST(FunctionBasedPaths, MomentArmFunctionOfAnotherType) {
  const std::string xml = withFunctions(
      "<moment_arm_functions>\n<Constant><value>0</value></Constant>\n</moment_arm_functions>\n");
  expectSetError(xml, "<Constant>",
                 "<Constant>: expected a MultivariatePolynomialFunction as moment_arm_functions");
}

TEST(FunctionBasedPaths, MomentArmFunctionsOnePerCoordinate) {
  const std::string xml = withFunctions(
      "<moment_arm_functions>\n" + polynomialElement(2, 0, "0.01") + "</moment_arm_functions>\n");
  expectSetError(xml, "<moment_arm_functions>",
                 "1 moment arm functions for 2 coordinates (expected one each)");
}

TEST(FunctionBasedPaths, SpeedFunctionOfTheWrongDimension) {
  const std::string xml =
      withFunctions("<lengthening_speed_function>\n" + polynomialElement(2, 0, "0.01") +
                    "</lengthening_speed_function>\n");
  expectSetError(xml, "<MultivariatePolynomialFunction><coefficients>0.01",
                 "<dimension> 2: expected 4 for lengthening_speed_function");
}

TEST(FunctionBasedPaths, SecondPathForAMuscle) {
  const std::string xml = setFile(kGood + pathElement("m", "q1 q2", "1 2 3 4 5 6"));
  expectSetError(xml, "<FunctionBasedPath name=\"m\"", "a second path for muscle 'm'");
}

TEST(FunctionBasedPaths, NotASet) {
  const std::string what = setError("<OpenSimDocument><Model/></OpenSimDocument>");
  EXPECT_NE(what.find("expected a <Set_FunctionBasedPath_>"), std::string::npos) << what;
}

TEST(FunctionBasedPaths, SetEntriesWithoutAModel) {
  const std::vector<FunctionBasedPathEntry> entries = readFunctionBasedPathSet(
      test::samplePath("data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml"));
  ASSERT_EQ(entries.size(), 80u);
  EXPECT_EQ(entries[0].force, "/forceset/addbrev_r");
  EXPECT_EQ(
      entries[0].coordinatePaths,
      (std::vector<std::string>{"/jointset/hip_r/hip_flexion_r", "/jointset/hip_r/hip_adduction_r",
                                "/jointset/hip_r/hip_rotation_r"}));
  EXPECT_EQ(entries[0].polynomial.order, 5);
  EXPECT_EQ(entries[0].polynomial.coefficients.size(), 56u);
  EXPECT_EQ(entries[0].polynomial.coefficients[0], 0.14245710812942461);
}

TEST(FunctionBasedPaths, BundledSetCoversRajagopal80) {
  ModelSpec spec = readOsim(test::samplePath("models/rajagopal80_fbp/subject_walk_scaled.osim"));
  const int n = applyFunctionBasedPathSet(
      test::samplePath("data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml"), spec);
  EXPECT_EQ(n, 80);
  for (const MuscleSpec& m : spec.muscles) EXPECT_TRUE(m.functionBasedPath.has_value()) << m.name;
}

}  // namespace
}  // namespace musco

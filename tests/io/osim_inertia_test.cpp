// OpenSim's rule for the inertia it gives Simbody (io/osim_inertia.hpp): valid inertias pass
// unchanged, massless bodies get none, invalid ones become the sphere ‖(Ixx, Iyy, Izz)‖/√3, and
// non-finite numbers are an error naming the body's element.
#include "io/osim_inertia.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"
#include "osim_tiny_model.hpp"

namespace musco {
namespace {

TEST(OpenSimInertia, ValidInertiaIsKept) {
  const std::array<double, 6> I{0.1, 0.2, 0.25, 0.01, -0.02, 0.03};
  const OpenSimInertia r = calcOpenSimInertia(2.0, I);
  EXPECT_EQ(r.inertia, I);
  EXPECT_TRUE(r.replacement.empty());
  // The triangle inequality holds with equality (a thin rod): valid.
  EXPECT_TRUE(isValidInertia({0.0, 1.0, 1.0, 0, 0, 0}));
}

TEST(OpenSimInertia, TriangleViolationBecomesASphere) {
  const std::array<double, 6> I{1e-4, 5e-4, 1e-4, 0, 0, 0};
  EXPECT_FALSE(isValidInertia(I));
  const OpenSimInertia r = calcOpenSimInertia(0.2, I);
  const double d = std::sqrt(1e-8 + 25e-8 + 1e-8) / std::sqrt(3.0);
  EXPECT_DOUBLE_EQ(r.inertia[0], d);
  EXPECT_EQ(r.inertia[0], r.inertia[1]);
  EXPECT_EQ(r.inertia[1], r.inertia[2]);
  EXPECT_EQ(r.inertia[3], 0.0);
  EXPECT_NE(r.replacement.find("invalid inertia 0.0001 0.0005 0.0001 0 0 0"), std::string::npos)
      << r.replacement;
}

TEST(OpenSimInertia, OversizedProductOrNegativeMomentIsInvalid) {
  EXPECT_FALSE(isValidInertia({1, 1, 1, 0.6, 0, 0}));  // |2 Ixy| > Izz
  EXPECT_FALSE(isValidInertia({1, 1, 1, 0, 0.6, 0}));
  EXPECT_FALSE(isValidInertia({1, 1, 1, 0, 0, 0.6}));
  EXPECT_TRUE(isValidInertia({1, 1, 1, 0.5, 0.5, 0.5}));
  EXPECT_FALSE(isValidInertia({-1e-3, 1, 1, 0, 0, 0}));
  EXPECT_EQ(calcOpenSimInertia(1.0, {1, 1, 1, 0.6, 0, 0}).inertia[3], 0.0);
}

TEST(OpenSimInertia, MasslessBodyHasNoInertia) {
  const OpenSimInertia r = calcOpenSimInertia(0.0, {1, 1, 1, 0, 0, 0});
  for (double v : r.inertia) EXPECT_EQ(v, 0.0);
  EXPECT_NE(r.replacement.find("massless"), std::string::npos);
  EXPECT_TRUE(calcOpenSimInertia(0.0, {0, 0, 0, 0, 0, 0}).replacement.empty());
}

TEST(OpenSimInertia, ReaderAppliesTheRuleAndRejectsNonFiniteNumbers) {
  std::string text = test::kTinyModel;
  const std::string valid = "<mass>2</mass>\n        <inertia>1 1 1 0 0 0</inertia>";
  const size_t at = text.find(valid);
  ASSERT_NE(at, std::string::npos);
  std::string invalid = text;
  invalid.replace(at, valid.size(), "<mass>2</mass>\n        <inertia>1 1 3 0 0 0</inertia>");
  const ModelSpec spec = readOsimString(invalid, "tiny.osim");
  const BodySpec& b = spec.bodies.at(2);
  ASSERT_EQ(b.name, "b");
  EXPECT_DOUBLE_EQ(b.inertia[0], std::sqrt(11.0 / 3.0));
  EXPECT_EQ(b.inertia[0], b.inertia[2]);
  EXPECT_FALSE(b.inertiaNote.empty());

  // NaN stops at the number parser, infinity at the body's magnitude bound (osim_bodies.cpp).
  std::string nan = text;
  nan.replace(at, valid.size(), "<mass>2</mass>\n        <inertia>1 nan 1 0 0 0</inertia>");
  const std::string message = test::messageOf([&] { readOsimString(nan, "tiny.osim"); });
  EXPECT_NE(message.find("tiny.osim:23: <inertia>: expected a number, found 'nan'"),
            std::string::npos)
      << message;
  std::string inf = text;
  inf.replace(at, valid.size(), "<mass>2</mass>\n        <inertia>1 inf 1 0 0 0</inertia>");
  const std::string infMessage = test::messageOf([&] { readOsimString(inf, "tiny.osim"); });
  EXPECT_NE(infMessage.find("tiny.osim:21: <Body name='b'>: inertia 1 inf 1 0 0 0: expected "
                            "finite values of magnitude at most 1e+06 kg m^2"),
            std::string::npos)
      << infMessage;
}

}  // namespace
}  // namespace musco

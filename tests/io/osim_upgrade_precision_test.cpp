// OpenSim 4 upgrades a 3.x model by printing the values it moves into 4.x elements at 6
// significant digits (io/osim_upgrade_precision.hpp): joint frames and inertias of 3.x files
// come out rounded, 4.x files and every other 3.x value are read as written.
#include "io/osim_upgrade_precision.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"

namespace musco {
namespace {

using internal::roundAsOpenSimUpgrade;
using test::named;

TEST(OsimUpgradePrecision, SixSignificantDigitsAsStdOstream) {
  EXPECT_EQ(roundAsOpenSimUpgrade(-0.42506489), -0.425065);
  EXPECT_EQ(roundAsOpenSimUpgrade(-0.0543288046), -0.0543288);
  EXPECT_EQ(roundAsOpenSimUpgrade(0.0815069876033182), 0.081507);
  EXPECT_EQ(roundAsOpenSimUpgrade(1234567.89), 1234570.0);
  EXPECT_EQ(roundAsOpenSimUpgrade(1.23456789e-7), 1.23457e-7);
  EXPECT_EQ(roundAsOpenSimUpgrade(0.0), 0.0);
  EXPECT_EQ(roundAsOpenSimUpgrade(-0.5), -0.5);
}

std::string threeX(const std::string& location, const std::string& inertia) {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="30000">
<Model name="m">
  <BodySet><objects>
    <Body name="ground"><mass>0</mass><Joint /></Body>
    <Body name="b">
      <mass>1.23456789</mass>
      <mass_center>0.123456789 0 0</mass_center>
      <inertia_xx>)" +
         inertia + R"(</inertia_xx><inertia_yy>1</inertia_yy><inertia_zz>1</inertia_zz>
      <Joint><PinJoint name="j">
        <parent_body>ground</parent_body>
        <location_in_parent>)" +
         location + R"(</location_in_parent>
        <orientation_in_parent>0.1234567 0 0</orientation_in_parent>
        <location>0 -0.42506489 0</location>
        <orientation>0 0 -0.0543288046</orientation>
      </PinJoint></Joint>
    </Body>
  </objects></BodySet>
</Model>
</OpenSimDocument>
)";
}

TEST(OsimUpgradePrecision, ThreeXJointFramesAndInertiasAreRounded) {
  const ModelSpec spec = readOsimString(
      threeX("-0.072437806 -0.067724738 0.08555243", "0.0815069876033182"), "m.osim");
  const JointSpec& j = named(spec.joints, "j");
  EXPECT_EQ(j.parentOffset.translation, (Vec3d{-0.0724378, -0.0677247, 0.0855524}));
  EXPECT_EQ(j.parentOffset.orientation, (Vec3d{0.123457, 0, 0}));
  EXPECT_EQ(j.childOffset.translation, (Vec3d{0, -0.425065, 0}));
  EXPECT_EQ(j.childOffset.orientation, (Vec3d{0, 0, -0.0543288}));
  const BodySpec& b = named(spec.bodies, "b");
  EXPECT_EQ(b.inertia[0], 0.081507);
  // Not part of the upgrade: read as written.
  EXPECT_EQ(b.mass, 1.23456789);
  EXPECT_EQ(b.massCenter[0], 0.123456789);
}

TEST(OsimUpgradePrecision, FourXValuesAreReadAsWritten) {
  const std::string four = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
<Model name="m">
  <Ground name="ground" />
  <BodySet><objects>
    <Body name="b"><mass>1</mass><inertia>0.0815069876033182 1 1 0 0 0</inertia></Body>
  </objects></BodySet>
  <JointSet><objects>
    <PinJoint name="j">
      <socket_parent_frame>ground_offset</socket_parent_frame>
      <socket_child_frame>/bodyset/b</socket_child_frame>
      <frames><PhysicalOffsetFrame name="ground_offset">
        <socket_parent>/ground</socket_parent>
        <translation>-0.072437806 0 0</translation>
        <orientation>0 0 -0.0543288046</orientation>
      </PhysicalOffsetFrame></frames>
    </PinJoint>
  </objects></JointSet>
</Model>
</OpenSimDocument>
)";
  const ModelSpec spec = readOsimString(four, "m.osim");
  const JointSpec& j = named(spec.joints, "j");
  EXPECT_EQ(j.parentOffset.translation[0], -0.072437806);
  EXPECT_EQ(j.parentOffset.orientation[2], -0.0543288046);
  EXPECT_EQ(named(spec.bodies, "b").inertia[0], 0.0815069876033182);
}

// README (file formats): the upgrade's rounding "moves gait10dof18musc's ankle by 1.1e-7 m".
// Every joint frame translation of the 3.x reference model (location_in_parent in the parent
// body, location in the child) as written, read here from the text, against the spec's: the
// ankles move by 1.1e-7 m (−0.42506489 → −0.425065 in the tibia); the largest move is the back
// joint's, 2.06e-7 m (−0.103175206 → −0.103175 in the pelvis).
TEST(OsimUpgradePrecision, Gait10dof18muscAnkleMovesBy1point1e7) {
  const std::string path = test::samplePath(
      "data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_subject01.osim");
  const std::string text = test::modelText(path);
  const ModelSpec spec = readOsim(path);
  const auto written = [&](size_t from, const std::string& tag) {
    const size_t at = text.find("<" + tag + ">", from);
    EXPECT_NE(at, std::string::npos) << tag;
    std::istringstream in(text.substr(at + tag.size() + 2, 200));
    Vec3d v{};
    in >> v[0] >> v[1] >> v[2];
    return v;
  };
  double worst = 0, ankles = 0;
  std::string where;
  int joints = 0;
  for (const JointSpec& j : spec.joints) {
    const size_t at = text.find("Joint name=\"" + j.name + "\"");
    if (at == std::string::npos) continue;  // ground's, or one the reader adds
    ++joints;
    const Vec3d parent = written(at, "location_in_parent"), child = written(at, "location");
    double move = 0;
    for (int i = 0; i < 3; ++i) {
      move = std::max(move, std::abs(parent[i] - j.parentOffset.translation[i]));
      move = std::max(move, std::abs(child[i] - j.childOffset.translation[i]));
    }
    if (j.name.rfind("ankle_", 0) == 0) {
      EXPECT_NEAR(move, 1.1e-7, 0.05e-7) << j.name;
      ankles = std::max(ankles, move);
    }
    if (move > worst) {
      worst = move;
      where = j.name;
    }
  }
  std::printf("%d joints: the ankles' frames move by %.3g m; the largest move %.3g m (%s)\n",
              joints, ankles, worst, where.c_str());
  EXPECT_GE(joints, 10);
  EXPECT_GT(ankles, 0);
  EXPECT_EQ(where, "back");
  EXPECT_NEAR(worst, 2.06e-7, 0.05 * 2.06e-7);
}

}  // namespace
}  // namespace musco

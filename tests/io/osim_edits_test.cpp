// Model edits (remove muscles, reserves, appended ForceSet actuators) and the summary; the weld
// edit is model/joint_welds (tests/model/joint_welds_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "io/model_edits.hpp"
#include "io/model_summary.hpp"
#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"
#include "osim_tiny_model.hpp"

namespace musco {
namespace {

using test::indexOf;
using test::messageOf;
using test::named;
using test::samplePath;

TEST(ModelEdits, RemoveMuscles) {
  ModelSpec spec = readOsim(samplePath("models/gait10dof18musc/gait10dof18musc.osim"));
  removeMuscles(spec, {"hamstrings_r", "soleus_l"});
  EXPECT_EQ(spec.muscles.size(), 16u);
  EXPECT_EQ(indexOf(spec.muscles, "hamstrings_r"), -1);
  EXPECT_EQ(messageOf([&] { removeMuscles(spec, {"hamstrings_r"}); }),
            "removeMuscles: the model has no muscle named 'hamstrings_r'");
}

TEST(ModelEdits, ReserveActuatorsFollowMocosRule) {
  // rajagopal18: 25 coordinates, 4 locked (subtalar, mtp), 2 dependent (knee betas); its 15
  // actuators include CoordinateActuators on the pelvis, hips and lumbar coordinates.
  const ModelSpec original =
      readOsim(samplePath("models/rajagopal18/subject_walk_armless_18musc.osim"));
  std::set<std::string> actuated;
  for (const ActuatorSpec& a : original.actuators)
    if (a.type == ActuatorSpec::Type::Coordinate)
      actuated.insert(original.coordinates[a.coordinate].name);
  ASSERT_FALSE(actuated.empty());

  ModelSpec spec = original;
  const ReservesAdded moco = addReserveActuators(spec, 50.0, 2.0);
  ASSERT_EQ(moco.added.size() + actuated.size(), 19u);
  ASSERT_EQ(spec.actuators.size(), original.actuators.size() + moco.added.size());
  for (const std::string& q : moco.added) EXPECT_EQ(actuated.count(q), 0u) << q;
  int skippedActuated = 0;
  for (const auto& [q, reason] : moco.skipped) {
    if (reason.rfind("has CoordinateActuator '", 0) == 0) {
      ++skippedActuated;
      EXPECT_EQ(actuated.count(q), 1u) << q;
    }
  }
  EXPECT_EQ(skippedActuated, static_cast<int>(actuated.size()));
  EXPECT_EQ(moco.skipped.size(), actuated.size() + 6);
  const ActuatorSpec& knee = named(spec.actuators, "reserve_jointset_walker_knee_r_knee_angle_r");
  EXPECT_EQ(knee.type, ActuatorSpec::Type::Coordinate);
  EXPECT_EQ(spec.coordinates[knee.coordinate].name, "knee_angle_r");
  EXPECT_EQ(knee.optimalForce, 50.0);
  EXPECT_EQ(knee.minControl, -2.0);
  EXPECT_EQ(knee.maxControl, 2.0);
  EXPECT_EQ(indexOf(spec.actuators, "reserve_jointset_hip_r_hip_flexion_r"), -1);
  const std::string summary = describeReserves(moco, 50.0);
  EXPECT_NE(summary.find("hip_flexion_r ("), std::string::npos) << summary;
  EXPECT_NE(summary.find("knee_angle_r_beta, knee_angle_l_beta (follows a coupler)"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("(locked)"), std::string::npos) << summary;

  // The explicit option keeps the add-everywhere rule.
  ModelSpec everywhere = original;
  addReserveActuators(everywhere, 50.0, 2.0, ReserveRule::AllCoordinates);
  ASSERT_EQ(everywhere.actuators.size(), original.actuators.size() + 19);
  EXPECT_EQ(named(everywhere.actuators, "reserve_jointset_hip_r_hip_flexion_r").optimalForce, 50.0);
  EXPECT_EQ(indexOf(everywhere.actuators, "reserve_jointset_mtp_r_mtp_angle_r"), -1);
  EXPECT_EQ(indexOf(everywhere.actuators, "reserve_jointset_patellofemoral_r_knee_angle_r_beta"),
            -1);
  EXPECT_NE(messageOf([&] {
              addReserveActuators(everywhere, 50.0, std::nullopt, ReserveRule::AllCoordinates);
            }).find("already has an actuator named 'reserve_jointset_ground_pelvis_pelvis_tilt'"),
            std::string::npos);

  ModelSpec gait = readOsim(samplePath("models/gait10dof18musc/gait10dof18musc.osim"));
  addReserveActuators(gait, 1.0, std::nullopt);
  EXPECT_EQ(gait.actuators.size(), 10u);
  EXPECT_TRUE(std::isinf(named(gait.actuators, "reserve_jointset_knee_l_knee_angle_l").maxControl));
}

TEST(ModelEdits, AppendActuatorsFromForceSet) {
  const std::string file =
      samplePath("data/gait10dof18musc/reference/static_optimization/gait10dof_Actuators_weak.xml");
  ModelSpec spec = readOsim(samplePath("models/gait10dof18musc/gait10dof18musc.osim"));
  appendActuators(spec, file);
  const std::string text = test::slurp(file);
  EXPECT_EQ(static_cast<int>(spec.actuators.size()), test::countOf(text, "<CoordinateActuator ") +
                                                         test::countOf(text, "<PointActuator ") +
                                                         test::countOf(text, "<TorqueActuator "));
  const ActuatorSpec& fy = named(spec.actuators, "FY");
  EXPECT_EQ(spec.bodies[fy.body].name, "pelvis");
  EXPECT_EQ(fy.direction, (Vec3d{0, 1, 0}));
  const ActuatorSpec& knee = named(spec.actuators, "knee_angle_r_reserve");
  EXPECT_EQ(spec.coordinates[knee.coordinate].name, "knee_angle_r");
  // A second time every name exists: all skipped (OpenSim's ForceSet::append), none replaced.
  const size_t before = spec.actuators.size();
  const std::vector<std::string> skipped = appendActuators(spec, file);
  EXPECT_EQ(spec.actuators.size(), before);
  EXPECT_EQ(skipped.size(), before);
  EXPECT_EQ(skipped.front(), "FX");
}

TEST(ModelEdits, AppendActuatorsUnknownCoordinate) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<ForceSet>\n<objects>\n"
      "  <CoordinateActuator name=\"r1\">\n    <coordinate>no_such_q</coordinate>\n"
      "  </CoordinateActuator>\n</objects>\n</ForceSet>\n</OpenSimDocument>\n";
  const std::string path = test::writeTemp("bad_actuators.xml", xml);
  ModelSpec spec = test::tinyModel();
  EXPECT_EQ(messageOf([&] { appendActuators(spec, path); }),
            path +
                ":5: <CoordinateActuator name='r1'>: <coordinate> refers to coordinate "
                "'no_such_q', which does not exist");
}

TEST(ModelSummary, ListsEverything) {
  std::ostringstream out;
  printModelSummary(test::tinyModel(), out);
  const std::string s = out.str();
  for (const char* expected :
       {"Model 'tiny' (tiny.osim, document version 40000)", "  b  mass 2 kg",
        "  j1  PinJoint  ground -> a", "  j2  CustomJoint  a -> b",
        "  q1  rotational (rad)  default 0.5  range [-1, 1]  joint j1", "  q3  translational (m)",
        "  m  Millard2012EquilibriumMuscle  Fmax 500 N  lopt 0.1 m  lTs 0.2 m  tendon compliant  "
        "pennation 0 rad  GeometryPath 3 points, 1 wraps",
        "  act1  CoordinateActuator on q1  optimal force 1  controls [-inf, inf]",
        "  couple  CoordinateCouplerConstraint  q3 = 1 * f(q2)",
        "  cyl  WrapCylinder on a  radius 0.05  length 0.1  quadrant all", "Skipped (0):"})
    EXPECT_NE(s.find(expected), std::string::npos) << "missing: " << expected << "\n" << s;
}

}  // namespace
}  // namespace musco

// Model edits (weld, remove muscles, reserves, appended ForceSet actuators) and the summary.
#include <gtest/gtest.h>

#include <cmath>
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
using test::named;
using test::samplePath;

ModelSpec tiny() { return readOsimString(test::kTinyModel, "tiny.osim"); }

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Every index in the spec points at the right thing after an edit.
void expectConsistent(const ModelSpec& spec) {
  const int nq = static_cast<int>(spec.coordinates.size());
  int q = 0;
  for (std::size_t j = 0; j < spec.joints.size(); ++j)
    for (int c : spec.joints[j].coordinates) {
      EXPECT_EQ(c, q++);
      EXPECT_EQ(spec.coordinates[c].joint, static_cast<int>(j));
    }
  EXPECT_EQ(q, nq);
  for (const MuscleSpec& m : spec.muscles)
    for (const PathPointSpec& p : m.path.points) {
      EXPECT_LT(p.coordinate, nq);
      for (int c : p.movingCoordinate) EXPECT_LT(c, nq);
    }
  for (const ActuatorSpec& a : spec.actuators) EXPECT_LT(a.coordinate, nq);
  for (const CouplerSpec& c : spec.couplers) EXPECT_LT(c.dependentCoordinate, nq);
}

TEST(ModelEdits, WeldRajagopalFeetAtIdentity) {
  ModelSpec spec = readOsim(samplePath("models/rajagopal18/subject_walk_armless_18musc.osim"));
  const ModelSpec before = spec;
  weldJoints(spec, {"subtalar_r", "subtalar_l", "mtp_r", "mtp_l"});
  EXPECT_EQ(spec.coordinates.size(), before.coordinates.size() - 4);
  EXPECT_EQ(indexOf(spec.coordinates, "mtp_angle_r"), -1);
  const JointSpec& mtp = named(spec.joints, "mtp_r");
  EXPECT_EQ(mtp.type, JointSpec::Type::Weld);
  EXPECT_TRUE(mtp.coordinates.empty());
  const JointSpec& old = named(before.joints, "mtp_r");
  EXPECT_EQ(mtp.parentOffset.translation, old.parentOffset.translation);  // default 0: identity
  EXPECT_EQ(mtp.parentOffset.orientation, old.parentOffset.orientation);
  EXPECT_EQ(spec.coordinates[spec.couplers[0].dependentCoordinate].name, "knee_angle_r_beta");
  const ActuatorSpec& hip = named(spec.actuators, "reserve_hip_flexion_r");
  EXPECT_EQ(spec.coordinates[hip.coordinate].name, "hip_flexion_r");
  expectConsistent(spec);
}

TEST(ModelEdits, WeldPinAtNonzeroDefaultFreezesDependents) {
  ModelSpec spec = tiny();
  weldJoints(spec, {"j1"});
  const JointSpec& j1 = named(spec.joints, "j1");
  EXPECT_EQ(j1.type, JointSpec::Type::Weld);
  EXPECT_NEAR(j1.parentOffset.orientation[2], 0.5, 1e-15);  // Rz(q1 default) folded into F
  EXPECT_NEAR(j1.parentOffset.orientation[0], 0.0, 1e-15);
  EXPECT_EQ(j1.parentOffset.translation, (Vec3d{0, 0, 0}));
  EXPECT_EQ(j1.childOffset.translation, (Vec3d{0, 0.1, 0}));
  // p2 is active at q1 = 0.5 ∈ [0, 1]: now a fixed point.
  EXPECT_EQ(spec.muscles[0].path.points[1].type, PathPointSpec::Type::Fixed);
  EXPECT_EQ(indexOf(spec.actuators, "act1"), -1);
  EXPECT_NE(spec.skipped.back().find("CoordinateActuator 'act1' (removed"), std::string::npos);
  ASSERT_EQ(spec.couplers.size(), 1u);
  EXPECT_EQ(spec.coordinates[spec.couplers[0].dependentCoordinate].name, "q3");
  expectConsistent(spec);
}

TEST(ModelEdits, WeldConditionalPointInactiveAtDefault) {
  ModelSpec spec =
      readOsimString(test::tinyWith("<range>0 1</range>", "<range>0.6 1</range>"), "t");
  weldJoints(spec, {"j1"});
  const PathPointSpec& p2 = spec.muscles[0].path.points[1];
  EXPECT_EQ(p2.type, PathPointSpec::Type::Conditional);
  EXPECT_EQ(p2.coordinate, -1);  // never active
}

TEST(ModelEdits, WeldCustomJointUsesItsTransform) {
  ModelSpec spec = tiny();
  weldJoints(spec, {"j2"});
  const JointSpec& j2 = named(spec.joints, "j2");
  // translation1 = 0.5·q2² + 0.1 along x at q2 = 0.
  EXPECT_EQ(j2.parentOffset.translation, (Vec3d{0.1, 0, 0}));
  EXPECT_EQ(spec.coordinates.size(), 1u);
  EXPECT_TRUE(spec.couplers.empty());  // its dependent coordinate q3 was welded
  expectConsistent(spec);
}

TEST(ModelEdits, WeldErrors) {
  ModelSpec spec = tiny();
  EXPECT_EQ(messageOf([&] { weldJoints(spec, {"nope"}); }),
            "weldJoints: the model has no joint named 'nope'");
  ModelSpec gait = readOsim(samplePath("models/gait10dof18musc/gait10dof18musc.osim"));
  EXPECT_EQ(messageOf([&] { weldJoints(gait, {"knee_r"}); }),
            "weldJoints: cannot weld joint 'knee_r': its axis 4 uses a SimmSpline, which model "
            "edits cannot evaluate");
}

TEST(ModelEdits, RemoveMuscles) {
  ModelSpec spec = readOsim(samplePath("models/gait10dof18musc/gait10dof18musc.osim"));
  removeMuscles(spec, {"hamstrings_r", "soleus_l"});
  EXPECT_EQ(spec.muscles.size(), 16u);
  EXPECT_EQ(indexOf(spec.muscles, "hamstrings_r"), -1);
  EXPECT_EQ(messageOf([&] { removeMuscles(spec, {"hamstrings_r"}); }),
            "removeMuscles: the model has no muscle named 'hamstrings_r'");
}

TEST(ModelEdits, ReserveActuators) {
  ModelSpec spec = readOsim(samplePath("models/rajagopal18/subject_walk_armless_18musc.osim"));
  const std::size_t before = spec.actuators.size();
  addReserveActuators(spec, 50.0, 2.0);
  // 25 coordinates, 4 locked (subtalar, mtp), 2 dependent (knee betas).
  ASSERT_EQ(spec.actuators.size(), before + 19);
  const ActuatorSpec& hip = named(spec.actuators, "reserve_jointset_hip_r_hip_flexion_r");
  EXPECT_EQ(hip.type, ActuatorSpec::Type::Coordinate);
  EXPECT_EQ(spec.coordinates[hip.coordinate].name, "hip_flexion_r");
  EXPECT_EQ(hip.optimalForce, 50.0);
  EXPECT_EQ(hip.minControl, -2.0);
  EXPECT_EQ(hip.maxControl, 2.0);
  EXPECT_EQ(indexOf(spec.actuators, "reserve_jointset_mtp_r_mtp_angle_r"), -1);
  EXPECT_EQ(indexOf(spec.actuators, "reserve_jointset_patellofemoral_r_knee_angle_r_beta"), -1);
  EXPECT_NE(messageOf([&] {
              addReserveActuators(spec, 50.0, std::nullopt);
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
  EXPECT_NE(messageOf([&] {
              appendActuators(spec, file);
            }).find(file + ": PointActuator 'FX': the model already has an actuator of this name"),
            std::string::npos);
}

TEST(ModelEdits, AppendActuatorsUnknownCoordinate) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"30000\">\n<ForceSet>\n<objects>\n"
      "  <CoordinateActuator name=\"r1\">\n    <coordinate>no_such_q</coordinate>\n"
      "  </CoordinateActuator>\n</objects>\n</ForceSet>\n</OpenSimDocument>\n";
  const std::string path = test::writeTemp("bad_actuators.xml", xml);
  ModelSpec spec = tiny();
  EXPECT_EQ(messageOf([&] { appendActuators(spec, path); }),
            path +
                ":5: <CoordinateActuator name='r1'>: <coordinate> refers to coordinate "
                "'no_such_q', which does not exist");
}

TEST(ModelSummary, ListsEverything) {
  std::ostringstream out;
  printModelSummary(tiny(), out);
  const std::string s = out.str();
  for (const char* expected :
       {"Model 'tiny' (tiny.osim, document version 40000)", "  b  mass 2 kg",
        "  j1  PinJoint  ground -> a", "  j2  CustomJoint  a -> b",
        "  q1  rotational (rad)  default 0.5  range [-1, 1]  joint j1", "  q3  translational (m)",
        "  m  Millard2012EquilibriumMuscle  Fmax 500 N  lopt 0.1 m  lTs 0.2 m  tendon compliant  "
        "pennation 0 rad  3 points, 1 wraps",
        "  act1  CoordinateActuator on q1  optimal force 1  controls [-inf, inf]",
        "  couple  CoordinateCouplerConstraint  q3 = 1 * f(q2)",
        "  cyl  WrapCylinder on a  radius 0.05  length 0.1  quadrant all", "Skipped (0):"})
    EXPECT_NE(s.find(expected), std::string::npos) << "missing: " << expected << "\n" << s;
}

}  // namespace
}  // namespace musco

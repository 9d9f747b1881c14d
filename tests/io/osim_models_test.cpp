// The seven sample models load; counts agree with independent text scans of the files, and
// spot-checked values, motion types and the coordinate tree order are OpenSim's.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io/model_summary.hpp"
#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"

namespace musco {
namespace {

using test::countOf;
using test::indexOf;
using test::named;
using test::samplePath;

const char* const kModels[] = {
    "models/gait10dof18musc/gait10dof18musc.osim",
    "models/gait10dof18musc/subject01.osim",
    "models/rajagopal18/subject_walk_armless_18musc.osim",
    "models/rajagopal80/subject_walk_armless.osim",
    "data/gait10dof18musc/reference/subject01_pipeline.osim",
    "data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_subject01.osim",
    "data/gait10dof18musc/reference/static_optimization/subject01_adjusted_spring.osim",
};

class SampleModel : public ::testing::TestWithParam<const char*> {};

TEST_P(SampleModel, CountsMatchTheFile) {
  const std::string path = samplePath(GetParam());
  const ModelSpec spec = readOsim(path);
  const std::string text = test::modelText(path);
  const bool ground4 = countOf(text, "<Ground") > 0;
  EXPECT_EQ(static_cast<int>(spec.bodies.size()), countOf(text, "<Body name=") + (ground4 ? 1 : 0));
  EXPECT_EQ(spec.bodies[0].name, "ground");
  int joints = 0;
  for (const char* tag : {"<CustomJoint ", "<PinJoint ", "<WeldJoint ", "<UniversalJoint "})
    joints += countOf(text, tag);
  EXPECT_EQ(static_cast<int>(spec.joints.size()), joints);
  EXPECT_EQ(static_cast<int>(spec.coordinates.size()), countOf(text, "<Coordinate name="));
  EXPECT_EQ(static_cast<int>(spec.muscles.size()), countOf(text, "<Millard2012EquilibriumMuscle "));
  EXPECT_EQ(static_cast<int>(spec.couplers.size()), countOf(text, "<CoordinateCouplerConstraint "));
  EXPECT_EQ(static_cast<int>(spec.wrapObjects.size()), countOf(text, "<WrapCylinder "));
  EXPECT_EQ(static_cast<int>(spec.actuators.size()), countOf(text, "<CoordinateActuator ") +
                                                         countOf(text, "<PointActuator ") +
                                                         countOf(text, "<TorqueActuator "));
  EXPECT_EQ(static_cast<int>(spec.limitForces.size()), countOf(text, "<CoordinateLimitForce "));
  int points = 0, wraps = 0;
  for (const MuscleSpec& m : spec.muscles) {
    points += static_cast<int>(m.path.points.size());
    wraps += static_cast<int>(m.path.wraps.size());
  }
  EXPECT_EQ(points, countOf(text, "<PathPoint ") + countOf(text, "<ConditionalPathPoint ") +
                        countOf(text, "<MovingPathPoint "));
  EXPECT_EQ(wraps, countOf(text, "<PathWrap "));
  // Tree order: a joint's parent body is ground or the child of an earlier joint, and the
  // coordinates are listed joint by joint.
  std::vector<bool> inTree(spec.bodies.size(), false);
  inTree[0] = true;
  int q = 0;
  for (const JointSpec& j : spec.joints) {
    EXPECT_TRUE(inTree[j.parentBody]) << j.name;
    inTree[j.childBody] = true;
    for (int c : j.coordinates) EXPECT_EQ(c, q++) << j.name;
  }
  EXPECT_EQ(q, static_cast<int>(spec.coordinates.size()));
  // Every model has display geometry, which is reported as skipped.
  EXPECT_FALSE(spec.skipped.empty());
  std::ostringstream summary;
  printModelSummary(spec, summary);
  EXPECT_NE(summary.str().find(spec.muscles.at(0).name), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(All, SampleModel, ::testing::ValuesIn(kModels));

TEST(OsimReader, Gait10dofValues) {
  const ModelSpec spec = readOsim(samplePath("models/gait10dof18musc/gait10dof18musc.osim"));
  EXPECT_EQ(spec.documentVersion, 40000);
  EXPECT_EQ(spec.gravity[1], -9.8066499999999994);
  const std::vector<std::string> order = {
      "pelvis_tilt",      "pelvis_tx",    "pelvis_ty",    "hip_flexion_r", "hip_flexion_l",
      "lumbar_extension", "knee_angle_r", "knee_angle_l", "ankle_angle_r", "ankle_angle_l"};
  ASSERT_EQ(spec.coordinates.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(spec.coordinates[i].name, order[i]);

  const CoordinateSpec& knee = named(spec.coordinates, "knee_angle_r");
  EXPECT_EQ(knee.motionType, CoordinateSpec::MotionType::Rotational);
  EXPECT_EQ(knee.range[0], -2.0943950999999998);
  EXPECT_EQ(knee.range[1], 0.17453293);
  EXPECT_EQ(named(spec.coordinates, "pelvis_ty").motionType,
            CoordinateSpec::MotionType::Translational);
  EXPECT_EQ(named(spec.coordinates, "pelvis_ty").defaultValue, 0.94999999999999996);

  const JointSpec& kneeJoint = named(spec.joints, "knee_r");
  EXPECT_EQ(kneeJoint.type, JointSpec::Type::Custom);
  const TransformAxisSpec& t1 = kneeJoint.spatialTransform[3];
  EXPECT_EQ(t1.function.type, FunctionSpec::Type::SimmSpline);
  ASSERT_EQ(t1.function.x.size(), 12u);
  EXPECT_EQ(t1.function.x[0], -2.0944);
  EXPECT_EQ(t1.function.y[7], -0.005227);
  EXPECT_EQ(t1.coordinates, std::vector<int>{indexOf(spec.coordinates, "knee_angle_r")});
  EXPECT_EQ(kneeJoint.spatialTransform[1].function.type, FunctionSpec::Type::Constant);
  EXPECT_EQ(kneeJoint.spatialTransform[0].axis, (Vec3d{0, 0, 1}));
  EXPECT_EQ(spec.bodies[kneeJoint.parentBody].name, "femur_r");
  EXPECT_EQ(spec.bodies[kneeJoint.childBody].name, "tibia_r");
  EXPECT_EQ(named(spec.joints, "subtalar_r").type, JointSpec::Type::Weld);

  const BodySpec& pelvis = named(spec.bodies, "pelvis");
  EXPECT_EQ(pelvis.mass, 11.776999999999999);
  EXPECT_EQ(pelvis.massCenter[0], -0.070699999999999999);
  EXPECT_EQ(pelvis.inertia[1], 0.087099999999999997);

  const MuscleSpec& ham = named(spec.muscles, "hamstrings_r");
  EXPECT_EQ(ham.maxIsometricForce, 2700);
  EXPECT_EQ(ham.optimalFiberLength, 0.109);
  EXPECT_EQ(ham.millard.minimumValue, 0.0);               // written in the file
  EXPECT_EQ(ham.millard.fiberStrainAtOneNormForce, 0.7);  // omitted: OpenSim default
  EXPECT_EQ(ham.millard.tendonStrainAtOneNormForce, 0.049);
  EXPECT_FALSE(ham.millard.fiberCurviness.has_value());
  EXPECT_EQ(ham.fiberDamping, 0.1);
  EXPECT_EQ(ham.defaultActivation, 0.05);
  EXPECT_EQ(ham.path.points.size(), 3u);
  EXPECT_EQ(spec.bodies[ham.path.points[1].body].name, "tibia_r");

  const MuscleSpec& psoas = named(spec.muscles, "iliopsoas_r");
  const PathPointSpec& p3 = psoas.path.points[2];
  EXPECT_EQ(p3.type, PathPointSpec::Type::Conditional);
  EXPECT_EQ(p3.coordinate, indexOf(spec.coordinates, "hip_flexion_r"));
  EXPECT_EQ(p3.range[0], -1.5708);

  const MuscleSpec& rf = named(spec.muscles, "rect_fem_r");
  const PathPointSpec& moving = rf.path.points.back();
  EXPECT_EQ(moving.type, PathPointSpec::Type::Moving);
  EXPECT_EQ(moving.movingCoordinate[0], indexOf(spec.coordinates, "knee_angle_r"));
  EXPECT_EQ(moving.movingFunction[0].type, FunctionSpec::Type::SimmSpline);
  EXPECT_EQ(moving.movingFunction[0].x.size(), 17u);
  EXPECT_EQ(moving.movingFunction[2].y[0], 0.0014);
}

TEST(OsimReader, Rajagopal18MixedFile) {
  const ModelSpec spec =
      readOsim(samplePath("models/rajagopal18/subject_walk_armless_18musc.osim"));
  EXPECT_EQ(spec.documentVersion, 30000);
  // OpenSim 4.5.1's inverse-dynamics columns are in tree order, and name the motion type.
  std::istringstream header(test::slurp(samplePath("data/rajagopal18/reference/opensim_id.sto")));
  std::string line;
  while (std::getline(header, line) && line.rfind("time", 0) != 0) {
  }
  std::istringstream labels(line);
  std::string label;
  labels >> label;  // time
  std::size_t i = 0;
  while (labels >> label) {
    ASSERT_LT(i, spec.coordinates.size());
    const CoordinateSpec& q = spec.coordinates[i++];
    const bool rotational = q.motionType == CoordinateSpec::MotionType::Rotational;
    EXPECT_EQ(label, q.name + (rotational ? "_moment" : "_force"));
  }
  EXPECT_EQ(i, spec.coordinates.size());
  EXPECT_EQ(named(spec.coordinates, "knee_angle_r_beta").motionType,
            CoordinateSpec::MotionType::Coupled);
  EXPECT_TRUE(named(spec.coordinates, "mtp_angle_r").locked);
  EXPECT_TRUE(named(spec.coordinates, "hip_flexion_r").clamped);

  const JointSpec& hip = named(spec.joints, "hip_r");  // 3.x joint inside the body
  // Written -0.0700429068100282; OpenSim's 3.x upgrade keeps 6 significant digits.
  EXPECT_EQ(hip.parentOffset.translation[0], -0.0700429);
  EXPECT_EQ(hip.spatialTransform[3].function.type, FunctionSpec::Type::Multiplier);
  EXPECT_EQ(hip.spatialTransform[3].function.scale, 1.24463193563914);
  EXPECT_EQ(hip.spatialTransform[3].function.inner.at(0).type, FunctionSpec::Type::Constant);
  const JointSpec& pf = named(spec.joints, "patellofemoral_r");
  EXPECT_EQ(pf.spatialTransform[0].function.type, FunctionSpec::Type::SimmSpline);
  EXPECT_EQ(pf.spatialTransform[0].function.y.at(2), -0.105582);
  EXPECT_EQ(pf.spatialTransform[3].function.inner.at(0).y.at(0), 0.0524);
  // inertia_zz 0.0815069876033182, to 6 significant digits as OpenSim's upgrade
  EXPECT_EQ(named(spec.bodies, "pelvis").inertia[2], 0.081507);

  const WrapObjectSpec& w = named(spec.wrapObjects, "Gmax1_at_pelvis_r");
  EXPECT_EQ(w.type, WrapObjectSpec::Type::Cylinder);
  EXPECT_EQ(w.radius, 0.045864767578382);
  EXPECT_EQ(w.length, 0.173913788063297);
  EXPECT_EQ(w.quadrant, "-x");
  EXPECT_EQ(w.xyzBodyRotation, (Vec3d{-0.6, 0.45, 0}));
  EXPECT_EQ(spec.bodies[w.body].name, "pelvis");

  const CouplerSpec& c = named(spec.couplers, "patellofemoral_knee_angle_r_con");
  EXPECT_TRUE(c.enforced);  // isDisabled false
  EXPECT_EQ(c.dependentCoordinate, indexOf(spec.coordinates, "knee_angle_r_beta"));
  EXPECT_EQ(c.independentCoordinates, std::vector<int>{indexOf(spec.coordinates, "knee_angle_r")});
  EXPECT_EQ(c.function.type, FunctionSpec::Type::Linear);
  EXPECT_EQ(c.function.coefficients, (std::vector<double>{1, 0}));

  const MuscleSpec& bf = named(spec.muscles, "bifemsh_r");  // 4.x-style ForceSet entry
  EXPECT_EQ(bf.maxIsometricForce, 557.11475409835998);
  EXPECT_TRUE(bf.ignoreTendonCompliance);
  EXPECT_EQ(bf.fiberDamping, 0.01);
  EXPECT_EQ(bf.defaultActivation, 0.01);
  EXPECT_EQ(bf.millard.minNormActiveFiberLength, 0.25);
  ASSERT_EQ(bf.path.wraps.size(), 1u);
  EXPECT_EQ(spec.wrapObjects[bf.path.wraps[0].wrapObject].name, "BF_at_gastroc_r");
  EXPECT_EQ(bf.path.wraps[0].range, (std::array<int, 2>{-1, -1}));

  const ActuatorSpec& lumbar = named(spec.actuators, "torque_lumbar_extension");
  EXPECT_EQ(lumbar.coordinate, indexOf(spec.coordinates, "lumbar_extension"));
  EXPECT_EQ(lumbar.optimalForce, 50);
  EXPECT_EQ(lumbar.minControl, -1);
}

TEST(OsimReader, Rajagopal80CouplersAndSkipped) {
  const ModelSpec spec = readOsim(samplePath("models/rajagopal80/subject_walk_armless.osim"));
  const CouplerSpec& c = named(spec.couplers, "patellofemoral_knee_angle_l_con");
  EXPECT_TRUE(c.enforced);  // isEnforced
  EXPECT_EQ(c.dependentCoordinate, indexOf(spec.coordinates, "knee_angle_l_beta"));
  const ActuatorSpec& tx = named(spec.actuators, "tau_pelvis_tx");
  EXPECT_EQ(tx.optimalForce, 10);
  EXPECT_TRUE(std::isinf(tx.maxControl));  // omitted: +∞
  EXPECT_EQ(spec.skipped.at(0).rfind("29 Marker (MarkerSet): R.ASIS", 0), 0u) << spec.skipped[0];
}

TEST(OsimReader, Gait1018ThreeXPathsAndThelenParametersIgnored) {
  const ModelSpec spec = readOsim(
      samplePath("data/gait10dof18musc/reference/muscle_lengths/walk_gait1018_subject01.osim"));
  const MuscleSpec& ham = named(spec.muscles, "hamstrings_r");
  EXPECT_EQ(ham.type, MuscleSpec::Type::Millard2012Equilibrium);
  EXPECT_EQ(ham.thelen.fmaxTendonStrain, 0.04);  // FmaxTendonStrain 0.033 belongs to Thelen
  EXPECT_EQ(ham.optimalFiberLength, 0.123631055838816);
  EXPECT_EQ(spec.bodies[ham.path.points[0].body].name, "pelvis");  // 3.x <body>
  const MuscleSpec& rf = named(spec.muscles, "rect_fem_r");
  const PathPointSpec& moving = rf.path.points.back();
  ASSERT_EQ(moving.type, PathPointSpec::Type::Moving);
  EXPECT_EQ(moving.movingFunction[0].type, FunctionSpec::Type::Multiplier);
  EXPECT_EQ(moving.movingFunction[0].scale, 0.988523);
  EXPECT_EQ(moving.movingCoordinate[1], indexOf(spec.coordinates, "knee_angle_r"));
  const MuscleSpec& psoas = named(spec.muscles, "iliopsoas_r");
  EXPECT_EQ(psoas.path.points[2].coordinate, indexOf(spec.coordinates, "hip_flexion_r"));
}

TEST(OsimReader, SpringModelActuatorsAndLimitForce) {
  const ModelSpec spec = readOsim(samplePath(
      "data/gait10dof18musc/reference/static_optimization/subject01_adjusted_spring.osim"));
  const CoordinateLimitForceSpec& f = named(spec.limitForces, "AnkleLimitSpringDamper");
  EXPECT_EQ(f.coordinate, indexOf(spec.coordinates, "ankle_angle_r"));
  EXPECT_EQ(f.upperStiffness, 30);
  EXPECT_EQ(f.lowerLimit, -90);
  EXPECT_EQ(f.transition, 2);
  EXPECT_FALSE(f.computeDissipationEnergy);
  const ActuatorSpec& fx = named(spec.actuators, "FX");
  EXPECT_EQ(fx.type, ActuatorSpec::Type::Point);
  EXPECT_EQ(spec.bodies[fx.body].name, "pelvis");
  EXPECT_EQ(fx.point, (Vec3d{-0.034, 0, 0}));
  EXPECT_EQ(fx.direction, (Vec3d{1, 0, 0}));
  EXPECT_TRUE(fx.forceIsGlobal);
  EXPECT_TRUE(std::isinf(fx.minControl) && fx.minControl < 0);
  const ActuatorSpec& mz = named(spec.actuators, "MZ");
  EXPECT_EQ(mz.type, ActuatorSpec::Type::Torque);
  EXPECT_EQ(spec.bodies[mz.bodyA].name, "pelvis");
  EXPECT_EQ(mz.bodyB, 0);
  EXPECT_EQ(mz.axis, (Vec3d{0, 0, 1}));
}

}  // namespace
}  // namespace musco

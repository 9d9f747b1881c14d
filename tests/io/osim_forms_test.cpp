// Both file forms in one hand-written 3.x document: defaults block skipped, joints inside
// bodies, wrapped functions, isDisabled, omitted properties taking each muscle type's
// OpenSim defaults, motion types from the CustomJoint axes, and what is skipped.
#include <gtest/gtest.h>

#include <cmath>

#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"

namespace musco {
namespace {

using test::indexOf;
using test::named;

const char* const kThreeX = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="20302">
<Model name="three">
  <defaults>
    <Thelen2003Muscle name="default"><max_isometric_force>1</max_isometric_force></Thelen2003Muscle>
  </defaults>
  <BodySet>
    <objects>
      <Body name="ground"><mass>0</mass><Joint /></Body>
      <Body name="thigh">
        <mass>3</mass>
        <inertia_xx>0.1</inertia_xx><inertia_yy>0.2</inertia_yy><inertia_zz>0.3</inertia_zz>
        <Joint>
          <CustomJoint name="hip">
            <parent_body>ground</parent_body>
            <location_in_parent>0 1 0</location_in_parent>
            <orientation_in_parent>0 0 0.1</orientation_in_parent>
            <location>0 0.2 0</location>
            <CoordinateSet><objects>
              <Coordinate name="flex"><motion_type>rotational</motion_type></Coordinate>
              <Coordinate name="slide" />
              <Coordinate name="bend" />
            </objects></CoordinateSet>
            <SpatialTransform>
              <TransformAxis name="rotation1">
                <coordinates>flex</coordinates><axis>0 0 1</axis>
              </TransformAxis>
              <TransformAxis name="rotation2">
                <coordinates>bend</coordinates><axis>1 0 0</axis>
                <function><LinearFunction><coefficients>2 0</coefficients></LinearFunction></function>
              </TransformAxis>
              <TransformAxis name="translation1">
                <coordinates>flex</coordinates><axis>1 0 0</axis>
                <function><SimmSpline><x>0 1</x><y>0 0.01</y></SimmSpline></function>
              </TransformAxis>
              <TransformAxis name="translation2">
                <coordinates>slide</coordinates><axis>0 1 0</axis>
                <function><LinearFunction><coefficients>-1 0.3</coefficients></LinearFunction></function>
              </TransformAxis>
            </SpatialTransform>
          </CustomJoint>
        </Joint>
      </Body>
    </objects>
  </BodySet>
  <ConstraintSet><objects>
    <PointConstraint name="pc" />
  </objects></ConstraintSet>
  <ForceSet><objects>
    <Thelen2003Muscle name="th">
      <isDisabled>true</isDisabled>
      <GeometryPath><PathPointSet><objects>
        <PathPoint name="a"><location>0 0 0</location><body>ground</body></PathPoint>
        <PathPoint name="b"><location>0 0 0</location><body>thigh</body></PathPoint>
      </objects></PathPointSet></GeometryPath>
      <pennation_angle>0.2</pennation_angle>
      <FmaxTendonStrain>0.033</FmaxTendonStrain>
      <some_future_property>7</some_future_property>
    </Thelen2003Muscle>
    <DeGrooteFregly2016Muscle name="dgf">
      <GeometryPath><PathPointSet><objects>
        <PathPoint name="a"><location>0 0 0</location><body>ground</body></PathPoint>
        <PathPoint name="b"><location>0 0 0</location><body>thigh</body></PathPoint>
      </objects></PathPointSet></GeometryPath>
      <ignore_passive_fiber_force>true</ignore_passive_fiber_force>
      <tendon_compliance_dynamics_mode>implicit</tendon_compliance_dynamics_mode>
    </DeGrooteFregly2016Muscle>
    <ExpressionBasedCoordinateForce name="ebcf" />
    <PointActuator name="pa"><body>thigh</body></PointActuator>
  </objects></ForceSet>
  <MarkerSet><objects><Marker name="m1" /><Marker name="m2" /></objects></MarkerSet>
  <ProbeSet><objects><JointInternalPowerProbe name="probe" /></objects></ProbeSet>
</Model>
</OpenSimDocument>
)";

TEST(OsimForms, ThreeXDocument) {
  const ModelSpec spec = readOsimString(kThreeX, "three.osim");
  EXPECT_EQ(spec.documentVersion, 20302);
  ASSERT_EQ(spec.bodies.size(), 2u);  // ground + thigh; the defaults block is not read
  EXPECT_EQ(named(spec.bodies, "thigh").inertia, (std::array<double, 6>{0.1, 0.2, 0.3, 0, 0, 0}));
  const JointSpec& hip = named(spec.joints, "hip");
  EXPECT_EQ(hip.parentBody, 0);
  EXPECT_EQ(hip.parentOffset.translation, (Vec3d{0, 1, 0}));
  EXPECT_EQ(hip.parentOffset.orientation, (Vec3d{0, 0, 0.1}));
  EXPECT_EQ(hip.childOffset.translation, (Vec3d{0, 0.2, 0}));
  // Missing function with one coordinate → Linear(1, 0); missing axes → Constant(0) on x/y/z.
  EXPECT_EQ(hip.spatialTransform[0].function.type, FunctionSpec::Type::Linear);
  EXPECT_EQ(hip.spatialTransform[0].function.coefficients, (std::vector<double>{1, 0}));
  EXPECT_EQ(hip.spatialTransform[2].function.type, FunctionSpec::Type::Constant);
  EXPECT_EQ(hip.spatialTransform[2].axis, (Vec3d{0, 0, 1}));
  EXPECT_EQ(hip.spatialTransform[5].axis, (Vec3d{0, 0, 1}));
  using MT = CoordinateSpec::MotionType;
  EXPECT_EQ(named(spec.coordinates, "flex").motionType, MT::Rotational);      // spline axis after
  EXPECT_EQ(named(spec.coordinates, "slide").motionType, MT::Translational);  // slope −1
  EXPECT_EQ(named(spec.coordinates, "bend").motionType, MT::Coupled);         // slope 2
  EXPECT_EQ(named(spec.coordinates, "slide").range, (std::array<double, 2>{-10, 10}));

  const MuscleSpec& th = named(spec.muscles, "th");
  EXPECT_EQ(th.type, MuscleSpec::Type::Thelen2003);
  EXPECT_FALSE(th.appliesForce);
  EXPECT_EQ(th.pennationAngleAtOptimal, 0.2);
  EXPECT_EQ(th.maxIsometricForce, 1000);  // not the defaults block's 1
  EXPECT_EQ(th.thelen.fmaxTendonStrain, 0.033);
  EXPECT_EQ(th.thelen.kShapePassive, 5.0);
  EXPECT_EQ(th.activationTimeConstant, 0.015);
  EXPECT_EQ(th.deactivationTimeConstant, 0.050);

  const MuscleSpec& dgf = named(spec.muscles, "dgf");
  EXPECT_EQ(dgf.type, MuscleSpec::Type::DeGrooteFregly2016);
  EXPECT_TRUE(dgf.appliesForce);
  EXPECT_EQ(dgf.activationTimeConstant, 0.015);
  EXPECT_EQ(dgf.deactivationTimeConstant, 0.060);
  EXPECT_EQ(dgf.fiberDamping, 0.0);
  EXPECT_EQ(dgf.degroote.activationDynamicsSmoothing, 0.1);
  EXPECT_EQ(dgf.degroote.activeForceWidthScale, 1.0);
  EXPECT_TRUE(dgf.degroote.ignorePassiveFiberForce);
  EXPECT_EQ(dgf.degroote.tendonComplianceDynamicsMode, "implicit");
  EXPECT_EQ(dgf.minControl, 0.0);
  EXPECT_EQ(dgf.maxControl, 1.0);

  const ActuatorSpec& pa = named(spec.actuators, "pa");
  EXPECT_EQ(pa.body, 1);
  EXPECT_EQ(pa.direction, (Vec3d{-1, 0, 0}));  // OpenSim's default
  EXPECT_FALSE(pa.forceIsGlobal);
  EXPECT_EQ(pa.optimalForce, 1.0);
  EXPECT_TRUE(std::isinf(pa.maxControl));

  const std::vector<std::string> skipped = {
      "PointConstraint 'pc' (ConstraintSet)", "ExpressionBasedCoordinateForce 'ebcf' (ForceSet)",
      "2 Marker (MarkerSet): m1, m2", "JointInternalPowerProbe 'probe' (ProbeSet)"};
  EXPECT_EQ(spec.skipped, skipped);
}

}  // namespace
}  // namespace musco

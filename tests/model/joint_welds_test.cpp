// weldJoints (model/joint_welds) and the transforms it uses (model/joint_transform): the welded
// model, built by SimbodyModel, puts every body where the original puts it at the default pose,
// and every muscle path has the original's length, at the default pose and at other poses of
// the coordinates that remain.
#include "model/joint_welds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../io/osim_test_util.hpp"
#include "../io/osim_tiny_model.hpp"
#include "common/error.hpp"
#include "io/osim_reader.hpp"
#include "model/joint_transform.hpp"
#include "model/path_geometry.hpp"
#include "model/simbody_model.hpp"
#include "simbody_test_models.hpp"

namespace musco {
namespace {

using namespace test;  // indexOf, named, messageOf, samplePath, the tiny model, test bodies

bool hasSkipped(const ModelSpec& spec, const std::string& text) {
  for (const std::string& s : spec.skipped)
    if (s.find(text) != std::string::npos) return true;
  return false;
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

/// Defaults completed by the enforced couplers.
Eigen::VectorXd defaultPose(const SimbodyModel& model) {
  const ModelSpec& spec = model.spec();
  Eigen::VectorXd q(spec.coordinates.size());
  for (std::size_t k = 0; k < spec.coordinates.size(); ++k) q[k] = spec.coordinates[k].defaultValue;
  model.completeCoupledCoordinates(q, nullptr, nullptr);
  return q;
}

/// The original's pose with the welded model's coordinates set by name, couplers completed.
Eigen::VectorXd originalPose(const SimbodyModel& original, const SimbodyModel& welded,
                             const Eigen::VectorXd& qWelded) {
  Eigen::VectorXd q = defaultPose(original);
  for (std::size_t k = 0; k < welded.spec().coordinates.size(); ++k)
    q[indexOf(original.spec().coordinates, welded.spec().coordinates[k].name)] = qWelded[k];
  original.completeCoupledCoordinates(q, nullptr, nullptr);
  return q;
}

struct Difference {
  double pose = 0.0;    ///< largest |X_GB entry difference| over all bodies (m or 1)
  double length = 0.0;  ///< largest muscle-tendon length difference (m)
};

Difference compare(const SimbodyModel& a, const Eigen::VectorXd& qa, const SimbodyModel& b,
                   const Eigen::VectorXd& qb) {
  auto wa = a.makeWorkspace();
  auto wb = b.makeWorkspace();
  a.setState(wa, 0.0, qa, Eigen::VectorXd::Zero(qa.size()));
  b.setState(wb, 0.0, qb, Eigen::VectorXd::Zero(qb.size()));
  Difference d;
  EXPECT_EQ(a.numBodies(), b.numBodies());
  for (int body = 1; body < a.numBodies(); ++body)
    d.pose = std::max(d.pose, (a.kinematics(wa).poseInGround(body).matrix() -
                               b.kinematics(wb).poseInGround(body).matrix())
                                  .cwiseAbs()
                                  .maxCoeff());
  EXPECT_EQ(a.spec().muscles.size(), b.spec().muscles.size());
  for (std::size_t m = 0; m < a.spec().muscles.size(); ++m) {
    const PathGeometry pa(a.spec(), a.spec().muscles[m].path, a.spec().muscles[m].name);
    const PathGeometry pb(b.spec(), b.spec().muscles[m].path, b.spec().muscles[m].name);
    auto sa = pa.makeWorkspace();
    auto sb = pb.makeWorkspace();
    d.length = std::max(d.length, std::abs(pa.calcLength(a.kinematics(wa), sa) -
                                           pb.calcLength(b.kinematics(wb), sb)));
  }
  return d;
}

/// Welded vs original at the default pose and at `poses` other poses of the remaining
/// coordinates (q₀ + 0.15·sin(7k + p)); returns the worst of each figure.
Difference compareAtPoses(const ModelSpec& original, const ModelSpec& welded, int poses) {
  const SimbodyModel a(original), b(welded);
  Difference worst;
  for (int p = 0; p <= poses; ++p) {
    Eigen::VectorXd q = defaultPose(b);
    if (p > 0)
      for (int k = 0; k < q.size(); ++k) q[k] += 0.15 * std::sin(7.0 * k + p);
    b.completeCoupledCoordinates(q, nullptr, nullptr);
    const Difference d = compare(a, originalPose(a, b, q), b, q);
    worst.pose = std::max(worst.pose, d.pose);
    worst.length = std::max(worst.length, d.length);
  }
  return worst;
}

/// The checks every real-model weld passes: consistent indices, and body poses and muscle
/// lengths within 1e-12 of the original's at the default and three other poses.
void expectSameAsOriginal(const ModelSpec& original, const ModelSpec& welded,
                          const std::string& what) {
  expectConsistent(welded);
  const Difference d = compareAtPoses(original, welded, 3);
  std::printf("%s: body poses within %.3g, muscle lengths within %.3g m\n", what.c_str(), d.pose,
              d.length);
  EXPECT_LT(d.pose, 1e-12) << what;
  EXPECT_LT(d.length, 1e-12) << what;
}

TEST(JointWelds, RajagopalFeetAtIdentityKeepOffsets) {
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
  expectSameAsOriginal(before, spec, "rajagopal18 feet welded");
}

TEST(JointWelds, RajagopalWalkerKneeSplinesAndThePatellaWeldedWithIt) {
  ModelSpec spec = readOsim(samplePath("models/rajagopal18/subject_walk_armless_18musc.osim"));
  // A bent knee (range 0 to 2.09 rad): the splines, the coupler and the patella all move.
  spec.coordinates[indexOf(spec.coordinates, "knee_angle_r")].defaultValue = 0.6;
  const ModelSpec before = spec;
  weldJoints(spec, {"walker_knee_r"});
  EXPECT_EQ(named(spec.joints, "walker_knee_r").type, JointSpec::Type::Weld);
  EXPECT_EQ(named(spec.joints, "patellofemoral_r").type, JointSpec::Type::Weld);
  EXPECT_EQ(spec.coordinates.size(), before.coordinates.size() - 2);
  EXPECT_EQ(indexOf(spec.coordinates, "knee_angle_r"), -1);
  EXPECT_EQ(indexOf(spec.coordinates, "knee_angle_r_beta"), -1);
  ASSERT_EQ(spec.couplers.size(), 1u);
  EXPECT_EQ(spec.couplers[0].name, "patellofemoral_knee_angle_l_con");
  EXPECT_TRUE(hasSkipped(spec,
                         "joint 'patellofemoral_r' (welded too: its coordinate "
                         "'knee_angle_r_beta' follows the welded coordinate 'knee_angle_r' "
                         "through CoordinateCouplerConstraint "
                         "'patellofemoral_knee_angle_r_con')"));
  EXPECT_TRUE(hasSkipped(spec,
                         "CoordinateCouplerConstraint 'patellofemoral_knee_angle_r_con' "
                         "(removed: its independent coordinate was welded"));
  expectSameAsOriginal(before, spec, "rajagopal18 walker_knee_r welded at 0.6 rad");
}

TEST(JointWelds, Gait10dofKneeFreezesMovingAndConditionalPoints) {
  ModelSpec spec = readOsim(samplePath("models/gait10dof18musc/gait10dof18musc.osim"));
  // −1.5 rad: rect_fem_r-P2 and vas_int_r-P3 active, med_gas_r-P2 not.
  spec.coordinates[indexOf(spec.coordinates, "knee_angle_r")].defaultValue = -1.5;
  const ModelSpec before = spec;
  weldJoints(spec, {"knee_r"});
  EXPECT_EQ(indexOf(spec.coordinates, "knee_angle_r"), -1);
  const auto point = [&](const char* muscle, const char* name) {
    return named(named(spec.muscles, muscle).path.points, name);
  };
  EXPECT_EQ(point("rect_fem_r", "rect_fem_r-P2").type, PathPointSpec::Type::Fixed);
  EXPECT_EQ(point("vasti_r", "vas_int_r-P3").type, PathPointSpec::Type::Fixed);
  EXPECT_EQ(point("gastroc_r", "med_gas_r-P2").type, PathPointSpec::Type::Conditional);
  EXPECT_EQ(point("gastroc_r", "med_gas_r-P2").coordinate, -1);  // never active
  const PathPointSpec& moving = point("vasti_r", "vas_int_r-P4");
  EXPECT_EQ(moving.movingCoordinate, (std::array<int, 3>{-1, -1, -1}));
  EXPECT_EQ(moving.movingFunction[0].type, FunctionSpec::Type::Constant);
  expectSameAsOriginal(before, spec, "gait10dof18musc knee_r welded at -1.5 rad");
}

TEST(JointWelds, PinAtNonzeroDefaultFreezesDependents) {
  ModelSpec spec = test::tinyModel();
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
  EXPECT_TRUE(hasSkipped(spec, "CoordinateActuator 'act1' (removed"));
  ASSERT_EQ(spec.couplers.size(), 1u);
  EXPECT_EQ(spec.coordinates[spec.couplers[0].dependentCoordinate].name, "q3");
  expectConsistent(spec);
}

TEST(JointWelds, ConditionalPointInactiveAtDefault) {
  ModelSpec spec =
      readOsimString(test::tinyWith("<range>0 1</range>", "<range>0.6 1</range>"), "t");
  weldJoints(spec, {"j1"});
  const PathPointSpec& p2 = spec.muscles[0].path.points[1];
  EXPECT_EQ(p2.type, PathPointSpec::Type::Conditional);
  EXPECT_EQ(p2.coordinate, -1);  // never active
}

TEST(JointWelds, CustomJointUsesItsTransform) {
  ModelSpec spec = test::tinyModel();
  weldJoints(spec, {"j2"});
  const JointSpec& j2 = named(spec.joints, "j2");
  // translation1 = 0.5·q2² + 0.1 along x at q2 = 0.
  EXPECT_EQ(j2.parentOffset.translation, (Vec3d{0.1, 0, 0}));
  EXPECT_EQ(spec.coordinates.size(), 1u);
  EXPECT_TRUE(spec.couplers.empty());  // its dependent coordinate q3 was welded
  EXPECT_TRUE(hasSkipped(
      spec, "CoordinateCouplerConstraint 'couple' (removed: its dependent coordinate was welded)"));
  expectConsistent(spec);
}

TEST(JointWelds, DisabledCouplerIsDropped) {
  ModelSpec spec = readOsimString(
      test::tinyWith("<CoordinateCouplerConstraint name=\"couple\">",
                     "<CoordinateCouplerConstraint name=\"couple\"><isEnforced>false</isEnforced>"),
      "t");
  ASSERT_FALSE(spec.couplers.at(0).enforced);
  weldJoints(spec, {"j2"});
  EXPECT_TRUE(spec.couplers.empty());
  EXPECT_TRUE(hasSkipped(spec, "CoordinateCouplerConstraint 'couple' (removed: it is disabled"));
}

TEST(JointWelds, Errors) {
  ModelSpec spec = test::tinyModel();
  EXPECT_EQ(messageOf([&] { weldJoints(spec, {"nope"}); }),
            "weldJoints: the model has no joint named 'nope'");
  // q3 (joint j2, with q2) follows q1 (joint j1): welding j1 would leave j2 with q2 only.
  ModelSpec coupled = readOsimString(
      test::tinyWith("<independent_coordinate_names>q2", "<independent_coordinate_names>q1"), "t");
  EXPECT_EQ(messageOf([&] { weldJoints(coupled, {"j1"}); }),
            "weldJoints: coupler 'couple' fixes coordinate 'q3' of joint 'j2' because its "
            "independent coordinate 'q1' is welded, but the joint keeps 'q2'; weld 'j2' too");
  weldJoints(coupled, {"j1", "j2"});
  EXPECT_TRUE(coupled.coordinates.empty());
}

FunctionSpec knots(FunctionSpec::Type type, std::vector<double> x, std::vector<double> y) {
  FunctionSpec f;
  f.type = type;
  f.x = std::move(x);
  f.y = std::move(y);
  return f;
}

/// ground →(joint under test)→ b1 →(pin)→ b2, every offset frame off the identity, the
/// coordinates of the joint under test at nonzero defaults.
ModelSpec twoLinks(JointSpec first) {
  ModelSpec spec;
  spec.name = "two_links";
  spec.file = "two_links.osim";
  BodySpec b1 = test::pointMass("b1", 1.0, {0.1, -0.2, 0.05});
  b1.inertia = {1, 2, 3, 0, 0, 0};
  BodySpec b2 = b1;
  b2.name = "b2";
  spec.bodies = {test::pointMass("ground", 0, {0, 0, 0}), b1, b2};
  first.name = "first";
  first.parentBody = 0;
  first.childBody = 1;
  first.parentOffset = {{0.1, 0.2, -0.3}, {0.3, -0.5, 0.7}};
  first.childOffset = {{-0.05, 0.1, 0.02}, {-0.2, 0.4, 0.1}};
  const double defaults[6] = {0.3, -0.4, 0.5, 0.2, -0.1, 0.25};
  for (std::size_t k = 0; k < first.coordinates.size(); ++k) {
    spec.coordinates.push_back(test::rotational("q" + std::to_string(k), 0));
    spec.coordinates.back().defaultValue = defaults[k];
  }
  JointSpec pin;
  pin.name = "pin";
  pin.type = JointSpec::Type::Pin;
  pin.parentBody = 1;
  pin.childBody = 2;
  pin.parentOffset = {{0, -0.4, 0.1}, {0.1, 0.2, 0.3}};
  pin.coordinates = {static_cast<int>(spec.coordinates.size())};
  spec.coordinates.push_back(test::rotational("r", 1));
  spec.coordinates.back().defaultValue = 0.8;
  spec.joints = {first, pin};
  return spec;
}

JointSpec jointOf(JointSpec::Type type, int numCoordinates) {
  JointSpec j;
  j.type = type;
  for (int k = 0; k < numCoordinates; ++k) j.coordinates.push_back(k);
  return j;
}

/// Six TransformAxes of three coordinates using every function type the reader accepts.
JointSpec splineCustomJoint() {
  JointSpec j = jointOf(JointSpec::Type::Custom, 3);
  using T = FunctionSpec::Type;
  auto& st = j.spatialTransform;
  st[0] = {
      {0}, {0.3, 0.2, 1.0}, knots(T::SimmSpline, {-1, 0, 0.5, 1, 2}, {-0.8, 0.1, 0.4, 0.9, 1.2})};
  FunctionSpec gcv =
      knots(T::GCVSpline, {-1, -0.5, 0, 0.5, 1, 1.5}, {0.2, 0.1, -0.3, 0.4, 0.6, 0.2});
  gcv.degree = 3;
  st[1] = {{1}, {1, 0, 0}, gcv};
  st[2] = {{}, {0, 1, 0}, test::constantFunction(0.2)};
  st[3] = {{0}, {1, 0, 0}, knots(T::NaturalCubicSpline, {-1, 0, 1, 2}, {0.01, 0.03, -0.02, 0.05})};
  st[4] = {{1}, {0, 1, 0.5}, knots(T::PiecewiseLinear, {-1, 0, 1}, {0.02, -0.04, 0.03})};
  FunctionSpec poly;
  poly.type = T::Polynomial;
  poly.coefficients = {0.1, -0.2, 0.05};
  FunctionSpec scaled;
  scaled.type = T::Multiplier;
  scaled.scale = 0.9;
  scaled.inner = {poly};
  st[5] = {{2}, {0, 0, 1}, scaled};
  return j;
}

/// Rotation axes all along z and translation axes all along x: OpenSim's cross-product rule
/// replaces the coordinate-free ones, whose Constant values then act about the new axes.
JointSpec dependentAxesCustomJoint() {
  JointSpec j = jointOf(JointSpec::Type::Custom, 2);
  auto& st = j.spatialTransform;
  st[0] = {{0}, {0, 0, 1}, test::linearFunction(1, 0)};
  st[1] = {{}, {0, 0, 1}, test::constantFunction(0.3)};
  st[2] = {{}, {0, 0, 1}, test::constantFunction(0.1)};
  st[3] = {{1}, {1, 0, 0}, test::linearFunction(1, 0)};
  st[4] = {{}, {1, 0, 0}, test::constantFunction(0.05)};
  st[5] = {{}, {1, 0, 0}, test::constantFunction(0.02)};
  return j;
}

TEST(JointWelds, EveryJointTypeKeepsTheDefaultPose) {
  const std::vector<std::pair<std::string, JointSpec>> cases = {
      {"Pin", jointOf(JointSpec::Type::Pin, 1)},
      {"Slider", jointOf(JointSpec::Type::Slider, 1)},
      {"Universal", jointOf(JointSpec::Type::Universal, 2)},
      {"Ball", jointOf(JointSpec::Type::Ball, 3)},
      {"Planar", jointOf(JointSpec::Type::Planar, 3)},
      {"Free", jointOf(JointSpec::Type::Free, 6)},
      {"Custom with spline functions", splineCustomJoint()},
      {"Custom with dependent axes", dependentAxesCustomJoint()}};
  for (const auto& [name, joint] : cases) {
    const ModelSpec before = twoLinks(joint);
    ModelSpec spec = before;
    weldJoints(spec, {"first"});
    ASSERT_EQ(spec.coordinates.size(), 1u) << name;
    EXPECT_EQ(spec.coordinates[0].name, "r");
    const FrameOffsetSpec& welded = spec.joints[0].parentOffset;
    const FrameOffsetSpec& old = before.joints[0].parentOffset;
    EXPECT_TRUE(welded.orientation != old.orientation || welded.translation != old.translation)
        << name << ": the transform at the default is not the identity";
    expectConsistent(spec);
    const Difference d = compareAtPoses(before, spec, 2);
    std::printf("%s welded: body poses within %.3g\n", name.c_str(), d.pose);
    EXPECT_LT(d.pose, 1e-14) << name;
  }
}

TEST(JointTransform, OffsetFrameRoundTripIncludingGimbalLock) {
  const double h = std::acos(-1.0) / 2;
  const std::vector<Vec3d> angles = {
      {0.3, -0.5, 0.7},     {-2.9, 1.2, 3.0},        {0.4, h, -0.3}, {1.1, -h, 0.6},
      {0.2, h - 1e-9, 0.5}, {-0.7, -h + 1e-12, 2.0}, {0, 0, 0}};
  double worst = 0.0;
  for (const Vec3d& a : angles) {
    const Eigen::Isometry3d X = calcOffsetTransform({{0.1, -0.2, 0.3}, a});
    const FrameOffsetSpec f = toFrameOffset(X);
    const double e = (calcOffsetTransform(f).matrix() - X.matrix()).cwiseAbs().maxCoeff();
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-15) << a[0] << " " << a[1] << " " << a[2];
  }
  std::printf("offset frame round trip: largest entry error %.3g\n", worst);
}

}  // namespace
}  // namespace musco

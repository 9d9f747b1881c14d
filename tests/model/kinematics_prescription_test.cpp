// PrescribedKinematics: column matching errors, degree conversion, locked and coupled
// coordinates, spline derivatives (a quintic natural spline reproduces quadratics exactly) and
// OpenSim's frame selection.
#include "model/kinematics_prescription.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "simbody_test_models.hpp"

namespace musco {
namespace {

/// theta(t) = 0.3 + 0.5 t − 0.2 t² (in the table's units), phi(t) = −0.1 + t², rows every 0.1 s
/// over [0, 1].
Table twoLinkTable(bool degrees) {
  Table table;
  table.sourceFile = "motion.mot";
  table.inDegrees = degrees;
  table.labels = {"theta", "/jointset/elbow/phi/value"};
  const int n = 11;
  table.data.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double t = 0.1 * i;
    table.time.push_back(t);
    table.data(i, 0) = 0.3 + 0.5 * t - 0.2 * t * t;
    table.data(i, 1) = -0.1 + t * t;
  }
  return table;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(Kinematics, QuadraticsAreReproducedWithTheirDerivatives) {
  const ModelSpec spec = test::TwoLink().spec(false);
  const PrescribedKinematics kin(twoLinkTable(false), spec);
  Eigen::VectorXd q, u, a;
  for (double t : {0.0, 0.37, 0.81, 1.0}) {
    kin.calc(t, q, u, a);
    EXPECT_NEAR(q[0], 0.3 + 0.5 * t - 0.2 * t * t, 1e-12);
    EXPECT_NEAR(u[0], 0.5 - 0.4 * t, 1e-10);
    EXPECT_NEAR(a[0], -0.4, 1e-8);
    EXPECT_NEAR(q[1], -0.1 + t * t, 1e-12);
    EXPECT_NEAR(u[1], 2 * t, 1e-10);
    EXPECT_NEAR(a[1], 2.0, 1e-8);
  }
}

TEST(Kinematics, DegreesConvertForRotationalCoordinatesOnly) {
  ModelSpec spec = test::TwoLink().spec(false);
  spec.coordinates[1].motionType = CoordinateSpec::MotionType::Translational;
  const PrescribedKinematics kin(twoLinkTable(true), spec);
  Eigen::VectorXd q, u, a;
  kin.calc(0.5, q, u, a);
  EXPECT_NEAR(q[0], (0.3 + 0.25 - 0.05) * M_PI / 180, 1e-13);
  EXPECT_NEAR(q[1], -0.1 + 0.25, 1e-12);
}

TEST(Kinematics, MissingCoordinateIsAnErrorUnlessLockedOrCoupled) {
  ModelSpec spec = test::TwoLink().spec(false);
  Table table = twoLinkTable(false);
  table.labels.pop_back();
  table.data.conservativeResize(Eigen::NoChange, 1);
  const std::string what = messageOf([&] { PrescribedKinematics(table, spec); });
  EXPECT_NE(what.find("motion.mot"), std::string::npos) << what;
  EXPECT_NE(what.find("no column for coordinate 'phi'"), std::string::npos) << what;

  spec.coordinates[1].locked = true;
  spec.coordinates[1].defaultValue = 0.25;
  const PrescribedKinematics locked(table, spec);
  Eigen::VectorXd q, u, a;
  locked.calc(0.5, q, u, a);
  EXPECT_DOUBLE_EQ(q[1], 0.25);
  EXPECT_DOUBLE_EQ(u[1], 0.0);
}

TEST(Kinematics, CoupledDependentsComeFromTheCouplerEvenWithAColumn) {
  ModelSpec spec = test::TwoLink().spec(false);
  CouplerSpec c;
  c.name = "c";
  c.independentCoordinates = {0};
  c.dependentCoordinate = 1;
  c.scaleFactor = 2.0;
  c.function = test::linearFunction(1.0, 0.1);
  spec.couplers = {c};
  const PrescribedKinematics kin(twoLinkTable(false), spec);
  ASSERT_EQ(kin.columns().ignored.size(), 1u);
  EXPECT_EQ(kin.columns().ignored[0], "/jointset/elbow/phi/value");
  Eigen::VectorXd q, u, a;
  kin.calc(0.5, q, u, a);
  EXPECT_NEAR(q[1], 2.0 * (q[0] + 0.1), 1e-14);
  EXPECT_NEAR(u[1], 2.0 * u[0], 1e-14);
  EXPECT_NEAR(a[1], 2.0 * a[0], 1e-14);
}

TEST(Kinematics, ExtraColumnsAreNamedUnlessAllowed) {
  const ModelSpec spec = test::TwoLink().spec(false);
  Table table = twoLinkTable(false);
  table.labels.push_back("arm_flex_r");
  table.labels.push_back("/jointset/elbow/phi/speed");
  table.data.conservativeResize(Eigen::NoChange, 4);
  table.data.col(2).setZero();
  table.data.col(3).setZero();
  const std::string what = messageOf([&] { PrescribedKinematics(table, spec); });
  EXPECT_NE(what.find("2 columns match no coordinate"), std::string::npos) << what;
  EXPECT_NE(what.find("'arm_flex_r', '/jointset/elbow/phi/speed'"), std::string::npos) << what;
  KinematicsOptions options;
  options.allowExtraColumns = true;
  const PrescribedKinematics kin(table, spec, options);
  EXPECT_EQ(kin.columns().ignored.size(), 2u);
}

TEST(Kinematics, WindowMustLieInsideTheData) {
  const PrescribedKinematics kin(twoLinkTable(false), test::TwoLink().spec(false));
  for (auto [t0, t1] : {std::pair{-0.1, 0.5}, std::pair{0.2, 1.2}}) {
    const std::string what = messageOf([&, t0 = t0, t1 = t1] { kin.selectFrames(t0, t1); });
    EXPECT_NE(what.find("must lie inside the data [0.000000, 1.000000] s"), std::string::npos)
        << what;
  }
  const std::string reversed = messageOf([&] { kin.selectFrames(0.6, 0.5); });
  EXPECT_NE(reversed.find("the time window [0.6, 0.5] s is reversed"), std::string::npos)
      << reversed;
}

TEST(Kinematics, FramesAreTheLastRowsAtOrBeforeTheWindowEnds) {
  const PrescribedKinematics kin(twoLinkTable(false), test::TwoLink().spec(false));
  const std::vector<int> frames = kin.selectFrames(0.25, 0.71);
  ASSERT_EQ(frames.size(), 6u);  // rows 0.2 … 0.7
  EXPECT_EQ(frames.front(), 2);
  EXPECT_EQ(frames.back(), 7);
  EXPECT_EQ(kin.selectFrames(0.0, 1.0).size(), 11u);
}

TEST(Kinematics, FilterKeepsThePaddedRows) {
  KinematicsOptions options;
  options.lowpassCutoffHz = 3.0;
  const PrescribedKinematics kin(twoLinkTable(false), test::TwoLink().spec(false), options);
  // 11 rows padded by floor(11/2) = 5 at each end (uniform grid: no resampling).
  ASSERT_EQ(kin.rowTimes().size(), 21u);
  EXPECT_NEAR(kin.rowTimes().front(), -0.5, 1e-12);
  EXPECT_NEAR(kin.rowTimes().back(), 1.5, 1e-12);
  EXPECT_EQ(kin.selectFrames(0.0, 1.0).front(), 5);
}

}  // namespace
}  // namespace musco

// Construction of the Millard curves: the default control polygons and joints listed in
// ../shared/docs/millard-curves.md §5.1 and §7, the corner rules of §2, and every parameter check.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "common/error.hpp"
#include "muscle/millard_active_force_length.hpp"
#include "muscle/millard_fiber_force_length.hpp"
#include "muscle/millard_force_velocity.hpp"
#include "muscle/millard_tendon_force_length.hpp"

namespace musco {
namespace {

// Control values are compared to the digits the doc prints (half a unit in the last place).
void expectPolygon(const BezierPolygon& actual, const BezierPolygon& expected, double tol,
                   const char* label) {
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(actual[i], expected[i], tol) << label << " [" << i << "]";
}

TEST(MillardCurveConstruction, DefaultControlPolygons) {
  const QuinticBezierSegment fv0 = makeForceVelocityCurve({}).getSegments()[0];
  expectPolygon(fv0.x, {-1, -0.971, -0.971, -0.929, -0.929, -0.9}, 1e-15, "f_V seg 0 X");
  expectPolygon(fv0.y, {0, 0, 0, 0.00525, 0.00525, 0.0125}, 1e-15, "f_V seg 0 Y");

  const QuinticBezierSegment pe1 = makeFiberForceLengthCurve({}).getSegments()[1];
  expectPolygon(pe1.x, {1.035, 1.2730188172, pe1.x[1], 1.4725188172, pe1.x[3], 1.7}, 5e-11,
                "f_PE seg 1 X");
  expectPolygon(pe1.y, {0.0035, 0.0511037634409, pe1.y[1], 0.350053763441, pe1.y[3], 1}, 5e-13,
                "f_PE seg 1 Y");

  const QuinticBezierSegment t0 = makeTendonForceLengthCurve({}).getSegments()[0];
  expectPolygon(t0.x, {1, 1.00185606061, t0.x[1], 1.00909469697, t0.x[3], 1.01447727273}, 5e-12,
                "f_T seg 0 X");
  expectPolygon(t0.y, {0, 0, t0.y[1], 0.0833333333333, t0.y[3], 0.166666666667}, 5e-13,
                "f_T seg 0 Y");
}

TEST(MillardCurveConstruction, InteriorPointsAreDoubled) {
  for (const SmoothSegmentedFunction& f :
       {makeActiveForceLengthCurve({}), makeForceVelocityCurve({}), makeFiberForceLengthCurve({}),
        makeTendonForceLengthCurve({})}) {
    for (const QuinticBezierSegment& s : f.getSegments()) {
      EXPECT_EQ(s.x[1], s.x[2]);
      EXPECT_EQ(s.x[3], s.x[4]);
      EXPECT_EQ(s.y[1], s.y[2]);
      EXPECT_EQ(s.y[3], s.y[4]);
    }
  }
}

TEST(MillardCurveConstruction, ActiveForceLengthJoints) {
  const SmoothSegmentedFunction f = makeActiveForceLengthCurve({});
  const auto& s = f.getSegments();
  ASSERT_EQ(s.size(), 5u);
  EXPECT_NEAR(s[0].x[5], 0.58705, 1e-15);
  EXPECT_NEAR(s[0].y[5], 0.405224, 1e-15);
  EXPECT_NEAR(f.calcDerivative(0.58705, 1), 1.25 * 0.810448 / (0.73 - 0.4441), 1e-12);
  EXPECT_NEAR(f.calcDerivative(0.58705, 1), 3.5434, 5e-5);
  EXPECT_NEAR(s[1].x[5], 0.84, 1e-15);
  EXPECT_NEAR(s[1].y[5], 0.905224, 1e-15);
  EXPECT_NEAR(f.calcDerivative(0.84, 1), 0.8616, 1e-12);
  EXPECT_EQ(s[2].x[5], 1.0);
  EXPECT_EQ(s[2].y[5], 1.0);
  EXPECT_NEAR(s[3].x[5], 1.43115, 1e-15);
  EXPECT_EQ(s[3].y[5], 0.5);
  EXPECT_NEAR(f.calcDerivative(1.43115, 1), -1.40390, 5e-6);
  EXPECT_EQ(s[4].x[5], 1.8123);
  EXPECT_EQ(f.calcValue(0.3), 0.1);
  EXPECT_EQ(f.calcValue(2.5), 0.1);
  // minimum_value moves only the outer segments.
  ActiveForceLengthParams p;
  p.minimumValue = 0.0;
  const SmoothSegmentedFunction g = makeActiveForceLengthCurve(p);
  for (int i = 1; i < 4; ++i) {
    EXPECT_EQ(g.getSegments()[i].x, s[i].x);
    EXPECT_EQ(g.getSegments()[i].y, s[i].y);
  }
  EXPECT_NE(g.getSegments()[0].y, s[0].y);
}

TEST(MillardCurveConstruction, CornerUsesSecondLineAndScaledCurviness) {
  EXPECT_DOUBLE_EQ(scaleCurviness(0.0), 0.1);
  EXPECT_DOUBLE_EQ(scaleCurviness(1.0), 0.9);
  // Tangents y = x and y = 2 − x meet at C = (1, 1); c = 0.5 puts A, B halfway along the legs.
  const QuinticBezierSegment s = calcCornerSegment(0, 0, 1, 2, 0, -1, 0.5, "test");
  EXPECT_EQ(s.x, (BezierPolygon{0, 0.5, 0.5, 1.5, 1.5, 2}));
  EXPECT_EQ(s.y, (BezierPolygon{0, 0.5, 0.5, 0.5, 0.5, 0}));
  // Parallel slopes: x_C is the midpoint, y_C on the second line.
  const QuinticBezierSegment p = calcCornerSegment(0, 0, 0, 2, 1, 0, 1.0, "test");
  EXPECT_EQ(p.x[1], 1.0);
  EXPECT_EQ(p.y[1], 1.0);
}

void expectError(const std::function<void()>& build, const std::string& curve,
                 const std::string& property) {
  try {
    build();
    ADD_FAILURE() << "no error for " << curve << " " << property;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(curve), std::string::npos) << message;
    EXPECT_NE(message.find(property), std::string::npos) << message;
  }
}

TEST(MillardCurveConstruction, CornerRejectsSShapes) {
  expectError([] { calcCornerSegment(0, 0, 1, 1, 1, 1.5, 0.5, "MyCurve"); }, "MyCurve", "S-shaped");
  expectError([] { calcCornerSegment(0, 0, 1, 1, 0.5, 0, 1.5, "MyCurve"); }, "MyCurve",
              "curviness");
}

TEST(MillardCurveConstruction, ActiveForceLengthChecks) {
  const char* n = "ActiveForceLengthCurve";
  auto with = [](auto edit) {
    return [edit] {
      ActiveForceLengthParams p;
      edit(p);
      makeActiveForceLengthCurve(p);
    };
  };
  expectError(with([](auto& p) { p.minNormActiveFiberLength = -0.1; }), n,
              "min_norm_active_fiber_length");
  expectError(with([](auto& p) { p.transitionNormFiberLength = 0.44; }), n,
              "transition_norm_fiber_length");
  expectError(with([](auto& p) { p.transitionNormFiberLength = 1.0; }), n,
              "transition_norm_fiber_length");
  expectError(with([](auto& p) { p.maxNormActiveFiberLength = 1.0; }), n,
              "max_norm_active_fiber_length");
  expectError(with([](auto& p) { p.minimumValue = -0.01; }), n, "minimum_value");
  expectError(with([](auto& p) { p.shallowAscendingSlope = -0.1; }), n, "shallow_ascending_slope");
  expectError(with([](auto& p) { p.shallowAscendingSlope = 0.9 / 0.27; }), n,
              "shallow_ascending_slope");
  EXPECT_NO_THROW(with([](auto& p) { p.shallowAscendingSlope = 0.99 * 0.9 / 0.27; })());
}

TEST(MillardCurveConstruction, ForceVelocityChecks) {
  const char* n = "ForceVelocityCurve";
  auto with = [](auto edit) {
    return [edit] {
      ForceVelocityParams p;
      edit(p);
      makeForceVelocityCurve(p);
    };
  };
  expectError(with([](auto& p) { p.maxEccentricVelocityForceMultiplier = 1.0; }), n,
              "max_eccentric_velocity_force_multiplier");
  expectError(with([](auto& p) { p.concentricSlopeAtVmax = -0.1; }), n, "concentric_slope_at_vmax");
  expectError(with([](auto& p) { p.concentricSlopeNearVmax = 0.0; }), n,
              "concentric_slope_near_vmax");
  expectError(with([](auto& p) { p.concentricSlopeNearVmax = 1.1; }), n,
              "concentric_slope_near_vmax");
  expectError(with([](auto& p) { p.isometricSlope = 1.0; }), n, "isometric_slope");
  expectError(with([](auto& p) { p.eccentricSlopeAtVmax = 0.4; }), n, "eccentric_slope_at_vmax");
  expectError(with([](auto& p) { p.eccentricSlopeNearVmax = 0.4; }), n,
              "eccentric_slope_near_vmax");
  expectError(with([](auto& p) { p.concentricCurviness = 1.1; }), n, "concentric_curviness");
  expectError(with([](auto& p) { p.eccentricCurviness = -0.1; }), n, "eccentric_curviness");
}

TEST(MillardCurveConstruction, ForceVelocityInverseChecks) {
  const char* n = "ForceVelocityInverseCurve";
  auto with = [](auto edit) {
    return [edit] {
      ForceVelocityParams p = defaultForceVelocityInverseParams();
      edit(p);
      makeForceVelocityInverseCurve(p);
    };
  };
  EXPECT_NO_THROW(with([](auto&) {})());
  expectError(with([](auto& p) { p.concentricSlopeAtVmax = 0.0; }), n, "concentric_slope_at_vmax");
  expectError(with([](auto& p) { p.concentricSlopeNearVmax = 1.0; }), n,
              "concentric_slope_near_vmax");
  expectError(with([](auto& p) { p.isometricSlope = 0.9; }), n, "isometric_slope");
  expectError(with([](auto& p) { p.eccentricSlopeAtVmax = 0.0; }), n, "eccentric_slope_at_vmax");
  expectError(with([](auto& p) { p.eccentricSlopeNearVmax = 0.05; }), n,
              "eccentric_slope_near_vmax");
  expectError(with([](auto& p) { p.eccentricCurviness = 2.0; }), n, "eccentric_curviness");
}

TEST(MillardCurveConstruction, FiberForceLengthChecks) {
  const char* n = "FiberForceLengthCurve";
  auto with = [](auto edit) {
    return [edit] {
      FiberForceLengthParams p;
      edit(p);
      makeFiberForceLengthCurve(p);
    };
  };
  expectError(with([](auto& p) { p.strainAtOneNormForce = 0.0; }), n, "strain_at_one_norm_force");
  expectError(with([](auto& p) { p.curviness = 0.5; }), n, "all set or all empty");
  expectError(with([](auto& p) {
                p.stiffnessAtLowForce = 0.2;
                p.stiffnessAtOneNormForce = 3.0;
              }),
              n, "all set or all empty");
  auto triple = [](double kLow, double kIso, double kappa) {
    return [=](FiberForceLengthParams& p) {
      p.stiffnessAtLowForce = kLow;
      p.stiffnessAtOneNormForce = kIso;
      p.curviness = kappa;
    };
  };
  expectError(with(triple(0.2, 1.0, 0.75)), n, "stiffness_at_one_norm_force");
  expectError(with(triple(0.0, 3.0, 0.75)), n, "stiffness_at_low_force");
  expectError(with(triple(1.5, 3.0, 0.75)), n, "stiffness_at_low_force");
  expectError(with(triple(0.2, 3.0, 1.2)), n, "curviness");
  // The triple set to the defaults gives the default curve.
  FiberForceLengthParams p;
  triple(0.2, 2.0 / 0.7, 0.75)(p);
  EXPECT_EQ(makeFiberForceLengthCurve(p).calcValue(1.4),
            makeFiberForceLengthCurve({}).calcValue(1.4));
}

TEST(MillardCurveConstruction, TendonForceLengthChecks) {
  const char* n = "TendonForceLengthCurve";
  auto with = [](auto edit) {
    return [edit] {
      TendonForceLengthParams p;
      edit(p);
      makeTendonForceLengthCurve(p);
    };
  };
  expectError(with([](auto& p) { p.strainAtOneNormForce = 0.0; }), n, "strain_at_one_norm_force");
  expectError(with([](auto& p) { p.normForceAtToeEnd = 0.5; }), n, "all set or all empty");
  auto triple = [](double k, double fToe, double kappa) {
    return [=](TendonForceLengthParams& p) {
      p.stiffnessAtOneNormForce = k;
      p.normForceAtToeEnd = fToe;
      p.curviness = kappa;
    };
  };
  expectError(with(triple(20.0, 2.0 / 3.0, 0.5)), n, "stiffness_at_one_norm_force");
  expectError(with(triple(30.0, 1.0, 0.5)), n, "norm_force_at_toe_end");
  expectError(with(triple(30.0, 0.0, 0.5)), n, "norm_force_at_toe_end");
  expectError(with(triple(30.0, 2.0 / 3.0, -0.5)), n, "curviness");
  TendonForceLengthParams p;
  triple(1.375 / 0.049, 2.0 / 3.0, 0.5)(p);
  EXPECT_EQ(makeTendonForceLengthCurve(p).calcValue(1.02),
            makeTendonForceLengthCurve({}).calcValue(1.02));
}

}  // namespace
}  // namespace musco

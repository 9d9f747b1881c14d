// F̂ = calcInextensibleTendonActiveFiberForce(a = 1) of OpenSim's static optimization
// (../shared/docs/opensim-algorithms.md §5.4) for Millard2012, Thelen2003 and DeGrooteFregly2016.
#include "muscle/rigid_tendon_force.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "muscle/thelen_curves.hpp"

namespace musco {
namespace {

MuscleSpec makeMuscle(MuscleSpec::Type type, double pennation) {
  MuscleSpec m;
  m.name = "test_muscle";
  m.type = type;
  m.maxIsometricForce = 1200.0;
  m.optimalFiberLength = 0.09;
  m.tendonSlackLength = 0.25;
  m.pennationAngleAtOptimal = pennation;
  m.maxContractionVelocity = 10.0;
  if (type != MuscleSpec::Type::Millard2012Equilibrium) m.fiberDamping = 0.0;
  return m;
}

// L_MT putting the fiber at l_f with a rigid tendon.
double pathLength(const MuscleSpec& m, double fiberLength) {
  const double h = m.optimalFiberLength * std::sin(m.pennationAngleAtOptimal);
  return m.tendonSlackLength + std::sqrt(fiberLength * fiberLength - h * h);
}

TEST(RigidTendonForce, PennationModel) {
  const double lo = 0.09, alpha = 0.3, alphaMax = std::acos(0.1);
  const RigidTendonPennation p(lo, alpha, alphaMax);
  EXPECT_DOUBLE_EQ(p.height, lo * std::sin(alpha));
  EXPECT_DOUBLE_EQ(p.minimumFiberLength, lo * std::sin(alpha) / std::sin(alphaMax));
  EXPECT_DOUBLE_EQ(p.calcFiberLength(lo * std::cos(alpha)), lo);
  EXPECT_NEAR(p.calcPennationAngle(lo), alpha, 1e-15);
  EXPECT_EQ(p.calcFiberLength(0.5 * p.minimumFiberLengthAlongTendon), p.minimumFiberLength);
  EXPECT_EQ(p.calcPennationAngle(p.minimumFiberLength), alphaMax);
  EXPECT_EQ(p.calcPennationAngle(0.5 * p.minimumFiberLength), alphaMax);
  const RigidTendonPennation straight(lo, 0.0, alphaMax);
  EXPECT_EQ(straight.minimumFiberLength, 0.0);
  EXPECT_EQ(straight.calcPennationAngle(lo), 0.0);
  EXPECT_EQ(straight.calcPennationAngle(0.0), 0.0);
  const RigidTendonPennation noMax(lo, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(noMax.minimumFiberLength, 0.01 * lo);
}

TEST(RigidTendonForce, AtOptimalLengthAndRest) {
  const double alpha = 0.3;
  for (MuscleSpec::Type type :
       {MuscleSpec::Type::Millard2012Equilibrium, MuscleSpec::Type::Thelen2003,
        MuscleSpec::Type::DeGrooteFregly2016}) {
    const MuscleSpec m = makeMuscle(type, alpha);
    const RigidTendonActiveForce force(m);
    const double f = force.calcActiveForceAtFullActivation(pathLength(m, m.optimalFiberLength), 0);
    double expected = 0.0;
    const char* label = "";
    if (type == MuscleSpec::Type::Millard2012Equilibrium) {
      // OpenSim's φ* = asin(h/l̃): h in metres over a normalized length of 1.
      const double h = m.optimalFiberLength * std::sin(alpha);
      expected = m.maxIsometricForce * std::sqrt(1.0 - h * h);
      label = "Millard: Fmax cos(phi*)";
    } else if (type == MuscleSpec::Type::Thelen2003) {
      expected = m.maxIsometricForce * std::cos(alpha);
      label = "Thelen: Fmax cos(alpha)";
    } else {
      // DGF f_L(1) = Σ b1j exp(−½ (1 − b2j)²/(b3j + b4j)²), f_V(0) = 1, no cos α.
      const double fL1 =
          0.8150671134243542 * std::exp(-0.5 * std::pow(1 - 1.055033428970575, 2) /
                                        std::pow(0.162384573599574 + 0.063303448465465, 2)) +
          0.433004984392647 * std::exp(-0.5 * std::pow(1 - 0.716775413397760, 2) /
                                       std::pow(-0.029947116970696 + 0.200356847296188, 2)) +
          0.1;
      expected = m.maxIsometricForce * fL1;
      label = "DeGrooteFregly: Fmax f_L(1)";
    }
    std::printf("%s = %.15g, measured %.15g\n", label, expected, f);
    EXPECT_NEAR(f, expected, 1e-12 * m.maxIsometricForce) << label;
  }
}

// Without pennation ṽ = L̇_MT/(l_o v_max), so OpenSim's own curve values (millard-curves.md §7)
// give F̂ directly: f_L(1.6) and f_V(−0.5) of the damped (default) and undamped muscle.
TEST(RigidTendonForce, MillardUsesTheMusclesRewrittenCurves) {
  MuscleSpec m = makeMuscle(MuscleSpec::Type::Millard2012Equilibrium, 0.0);
  const double lMT = pathLength(m, 1.6 * m.optimalFiberLength);
  const double vMT = -0.5 * m.optimalFiberLength * m.maxContractionVelocity;
  const double damped = RigidTendonActiveForce(m).calcActiveForceAtFullActivation(lMT, vMT);
  EXPECT_NEAR(damped, m.maxIsometricForce * 0.263026883711905 * 0.158085604441698, 1e-10);
  m.fiberDamping = 0.0;
  const double undamped = RigidTendonActiveForce(m).calcActiveForceAtFullActivation(lMT, vMT);
  EXPECT_NEAR(undamped, m.maxIsometricForce * 0.263661676263505 * 0.163722708966005, 1e-10);
  std::printf("Millard F at l~ 1.6, v~ -0.5: damped %.12g N, undamped %.12g N\n", damped, undamped);
}

TEST(RigidTendonForce, MillardZeroBelowMinimumOrNaNSpeed) {
  const MuscleSpec m = makeMuscle(MuscleSpec::Type::Millard2012Equilibrium, 0.2);
  const RigidTendonActiveForce force(m);
  EXPECT_DOUBLE_EQ(force.getMinimumFiberLength(), 0.4441 * m.optimalFiberLength);
  const double atMin = pathLength(m, force.getMinimumFiberLength());
  EXPECT_EQ(force.calcActiveForceAtFullActivation(atMin - 1e-9, 0.0), 0.0);
  EXPECT_GT(force.calcActiveForceAtFullActivation(atMin + 1e-6, 0.0), 0.0);
  EXPECT_EQ(force.calcActiveForceAtFullActivation(pathLength(m, m.optimalFiberLength),
                                                  std::numeric_limits<double>::quiet_NaN()),
            0.0);
}

TEST(RigidTendonForce, ThelenInvertsItsVelocityLaw) {
  const MuscleSpec m = makeMuscle(MuscleSpec::Type::Thelen2003, 0.25);
  const RigidTendonActiveForce force(m);
  const RigidTendonPennation& pen = force.getPennation();
  double worst = 0.0;
  for (double lNorm : {0.7, 1.0, 1.3}) {
    for (double vNormMT : {-0.8, -0.3, 0.0, 0.2, 0.6}) {
      const double lf = lNorm * m.optimalFiberLength;
      const double vMT = vNormMT * m.optimalFiberLength * m.maxContractionVelocity;
      const double f = force.calcActiveForceAtFullActivation(pathLength(m, lf), vMT);
      const double cosPhi = std::cos(pen.calcPennationAngle(lf));
      const double fL = calcThelenActiveForceLength(lNorm, m.thelen.kShapeActive).value;
      const double fV = f / (m.maxIsometricForce * fL * cosPhi);
      const double g = calcThelenNormFiberVelocity(1.0, fL, fL * fV, {}).value;
      worst = std::max(worst, std::abs(g - vNormMT * cosPhi));
      EXPECT_LT(std::abs(g - vNormMT * cosPhi), 1e-6) << lNorm << " " << vNormMT;
    }
  }
  std::printf("Thelen F: worst |g(f_L f_V) - v~| = %.3g\n", worst);
  // Fiber at its minimum length: no force.
  EXPECT_EQ(force.calcActiveForceAtFullActivation(m.tendonSlackLength, 0.0), 0.0);
}

TEST(RigidTendonForce, DeGrooteFreglyIsAlongTheFiber) {
  const MuscleSpec m = makeMuscle(MuscleSpec::Type::DeGrooteFregly2016, 0.0);
  const RigidTendonActiveForce force(m);
  // Without pennation, f_V(ṽ) from the published closed form at ṽ = −0.25.
  const double v = -0.25;
  const double fV = -0.3211346127989808 * std::asinh(-8.149 * v - 0.374) + 0.8825327733249912;
  const double f = force.calcActiveForceAtFullActivation(pathLength(m, m.optimalFiberLength),
                                                         v * m.optimalFiberLength * 10.0);
  const double f0 = force.calcActiveForceAtFullActivation(pathLength(m, m.optimalFiberLength), 0);
  EXPECT_NEAR(f / f0, fV, 1e-14);
}

}  // namespace
}  // namespace musco

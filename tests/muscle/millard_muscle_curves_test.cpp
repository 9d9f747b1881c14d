// The curve rewrites of Millard2012EquilibriumMuscle (../shared/docs/millard-curves.md §6),
// checked through OpenSim's reference values of §7 for the rewritten curves.
#include "muscle/millard_muscle_curves.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace musco {
namespace {

MuscleSpec millardMuscle(double damping, bool rigidTendon) {
  MuscleSpec m;
  m.name = "soleus_r";
  m.fiberDamping = damping;
  m.ignoreTendonCompliance = rigidTendon;
  return m;
}

TEST(MillardMuscleCurves, DefaultMuscleIsDampedAndZeroesTheFloors) {
  const MillardMuscleCurves c(millardMuscle(0.1, false));
  EXPECT_TRUE(c.damped);
  EXPECT_NEAR(c.activeForceLength.calcValue(0.5), 0.0985324896187614, 1e-11);
  EXPECT_NEAR(c.activeForceLength.calcValue(1.6), 0.263026883711905, 1e-11);
  EXPECT_EQ(c.forceVelocity.getMinSlope(), 0.0);
  EXPECT_EQ(c.forceVelocity.getMaxSlope(), 0.0);
  EXPECT_NEAR(c.forceVelocity.calcValue(-0.5), 0.158085604441698, 1e-11);
  // The internal inverse always uses half the near-vmax slopes.
  EXPECT_NEAR(c.forceVelocityInverse.calcValue(0.1), -0.623821726413823, 1e-11);
  EXPECT_NEAR(c.forceVelocityInverse.calcValue(1.2), 0.0727384571167853, 1e-11);
  EXPECT_NEAR(c.fiberForceLength.calcValue(1.4), 0.262889776607139, 1e-11);
  EXPECT_NEAR(c.tendonForceLength.calcValue(1.02), 0.26093598261493, 1e-11);
}

TEST(MillardMuscleCurves, RigidTendonIsTreatedAsDampedWhateverTheDamping) {
  MuscleSpec m = millardMuscle(0.0, true);
  m.millard.concentricSlopeAtVmax = 0.1;
  const MillardMuscleCurveParams p = calcMillardMuscleCurveParams(m);
  EXPECT_TRUE(p.damped);
  EXPECT_EQ(p.activeForceLength.minimumValue, 0.0);
  EXPECT_EQ(p.forceVelocity.concentricSlopeAtVmax, 0.0);
  EXPECT_EQ(p.forceVelocity.eccentricSlopeAtVmax, 0.0);
  EXPECT_EQ(p.forceVelocityInverse.concentricSlopeAtVmax, 0.125);
  EXPECT_EQ(p.forceVelocityInverse.eccentricSlopeAtVmax, 0.075);
}

TEST(MillardMuscleCurves, ElasticUndampedRaisesTheFloors) {
  // Damping below 0.001 counts as none.
  const MillardMuscleCurves c(millardMuscle(0.0009, false));
  EXPECT_FALSE(c.damped);
  EXPECT_NEAR(c.activeForceLength.calcValue(0.5), 0.117653354928088, 1e-11);
  EXPECT_NEAR(c.forceVelocity.calcValue(-0.5), 0.163722708966005, 1e-11);
  EXPECT_NEAR(c.forceVelocity.calcValue(-1.2), -0.025, 1e-11);
  EXPECT_NEAR(c.forceVelocityInverse.calcValue(0.5), -0.169084471713424, 1e-11);

  MuscleSpec m = millardMuscle(0.0, false);
  m.millard.minimumValue = 0.2;
  m.millard.concentricSlopeAtVmax = 0.2;
  const MillardMuscleCurveParams p = calcMillardMuscleCurveParams(m);
  EXPECT_EQ(p.activeForceLength.minimumValue, 0.2);
  EXPECT_EQ(p.forceVelocity.concentricSlopeAtVmax, 0.2);
  EXPECT_EQ(p.forceVelocity.eccentricSlopeAtVmax, 0.075);
  EXPECT_EQ(p.forceVelocityInverse.concentricSlopeAtVmax, 0.125);
}

TEST(MillardMuscleCurves, ErrorsNameTheMuscle) {
  MuscleSpec m = millardMuscle(0.0, false);
  m.minimumActivation = 0.005;
  try {
    MillardMuscleCurves c(m);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'soleus_r'"), std::string::npos) << message;
    EXPECT_NE(message.find("minimum_activation"), std::string::npos) << message;
  }
  m = millardMuscle(0.1, false);
  m.millard.isometricSlope = 0.5;
  try {
    MillardMuscleCurves c(m);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("Millard2012EquilibriumMuscle 'soleus_r': ForceVelocityCurve: "
                           "isometric_slope"),
              std::string::npos)
        << message;
  }
}

}  // namespace
}  // namespace musco

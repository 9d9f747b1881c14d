// MuscleSpec → DeGrooteFregly2016Parameters (muscle-model.md §Converting OpenSim muscles).
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "muscle/muscle_conversion.hpp"

namespace musco {
namespace {

MuscleSpec commonSpec(MuscleSpec::Type type) {
  MuscleSpec m;
  m.name = "soleus_r";
  m.type = type;
  m.appliesForce = true;
  m.minControl = 0.02;
  m.maxControl = 0.9;
  m.maxIsometricForce = 3549;
  m.optimalFiberLength = 0.044;
  m.tendonSlackLength = 0.281;
  m.pennationAngleAtOptimal = 0.4363;
  m.maxContractionVelocity = 12;
  m.ignoreTendonCompliance = false;
  m.ignoreActivationDynamics = true;
  m.defaultActivation = 0.07;
  return m;
}

void expectCommon(const DeGrooteFregly2016Parameters& p) {
  EXPECT_EQ(p.name, "soleus_r");
  EXPECT_TRUE(p.appliesForce);
  EXPECT_EQ(p.minControl, 0.02);
  EXPECT_EQ(p.maxControl, 0.9);
  EXPECT_EQ(p.maxIsometricForce, 3549);
  EXPECT_EQ(p.optimalFiberLength, 0.044);
  EXPECT_EQ(p.tendonSlackLength, 0.281);
  EXPECT_EQ(p.pennationAngleAtOptimal, 0.4363);
  EXPECT_EQ(p.maxContractionVelocity, 12);
  EXPECT_FALSE(p.ignoreTendonCompliance);
  EXPECT_TRUE(p.ignoreActivationDynamics);
  EXPECT_EQ(p.defaultActivation, 0.07);
}

TEST(Conversion, Millard) {
  MuscleSpec m = commonSpec(MuscleSpec::Type::Millard2012Equilibrium);
  m.activationTimeConstant = 0.011;
  m.deactivationTimeConstant = 0.045;
  m.fiberDamping = 0.12;
  m.millard.fiberStrainAtOneNormForce = 0.65;
  m.millard.tendonStrainAtOneNormForce = 0.045;
  m.thelen.fmaxMuscleStrain = 0.9;  // must not be used
  const DeGrooteFregly2016Parameters p = convertToDeGrooteFregly2016(m);
  expectCommon(p);
  EXPECT_EQ(p.activationTimeConstant, 0.011);
  EXPECT_EQ(p.deactivationTimeConstant, 0.045);
  EXPECT_EQ(p.fiberDamping, 0.12);
  EXPECT_EQ(p.passiveFiberStrainAtOneNormForce, 0.65);
  EXPECT_EQ(p.tendonStrainAtOneNormForce, 0.045);
  // DeGrooteFregly2016 defaults for what Millard does not have.
  EXPECT_EQ(p.activeForceWidthScale, 1.0);
  EXPECT_EQ(p.activationDynamicsSmoothing, 0.1);
  EXPECT_FALSE(p.ignorePassiveFiberForce);
  EXPECT_EQ(p.tendonDynamicsMode, TendonDynamicsMode::Explicit);
  const DeGrooteFregly2016Muscle muscle(p);  // valid parameters
  EXPECT_EQ(muscle.getActivationDynamics().getActivationTimeConstant(), 0.011);
}

TEST(Conversion, MillardWithReaderDefaults) {
  MuscleSpec m;  // what the reader produces for a Millard muscle that omits everything
  m.name = "bare";
  const DeGrooteFregly2016Parameters p = convertToDeGrooteFregly2016(m);
  EXPECT_EQ(p.fiberDamping, 0.1);
  EXPECT_EQ(p.passiveFiberStrainAtOneNormForce, 0.7);
  EXPECT_EQ(p.tendonStrainAtOneNormForce, 0.049);
  EXPECT_EQ(p.activationTimeConstant, 0.010);
  EXPECT_EQ(p.deactivationTimeConstant, 0.040);
  EXPECT_EQ(p.defaultActivation, 0.05);
}

TEST(Conversion, Thelen) {
  MuscleSpec m = commonSpec(MuscleSpec::Type::Thelen2003);
  m.activationTimeConstant = 0.015;
  m.deactivationTimeConstant = 0.050;
  m.fiberDamping = 0.3;  // ignored: Thelen2003Muscle has no damping
  m.thelen.fmaxMuscleStrain = 0.55;
  m.thelen.fmaxTendonStrain = 0.033;
  m.millard.tendonStrainAtOneNormForce = 0.2;  // must not be used
  const DeGrooteFregly2016Parameters p = convertToDeGrooteFregly2016(m);
  expectCommon(p);
  EXPECT_EQ(p.activationTimeConstant, 0.015);
  EXPECT_EQ(p.deactivationTimeConstant, 0.050);
  EXPECT_EQ(p.fiberDamping, 0.0);
  EXPECT_EQ(p.passiveFiberStrainAtOneNormForce, 0.55);
  EXPECT_EQ(p.tendonStrainAtOneNormForce, 0.033);
}

TEST(Conversion, DeGrooteFreglyAsIs) {
  MuscleSpec m = commonSpec(MuscleSpec::Type::DeGrooteFregly2016);
  m.activationTimeConstant = 0.02;
  m.deactivationTimeConstant = 0.07;
  m.fiberDamping = 0.01;
  m.degroote.activeForceWidthScale = 1.4;
  m.degroote.passiveFiberStrainAtOneNormForce = 0.5;
  m.degroote.tendonStrainAtOneNormForce = 0.06;
  m.degroote.activationDynamicsSmoothing = 10;
  m.degroote.ignorePassiveFiberForce = true;
  m.degroote.tendonComplianceDynamicsMode = "implicit";
  const DeGrooteFregly2016Parameters p = convertToDeGrooteFregly2016(m);
  expectCommon(p);
  EXPECT_EQ(p.fiberDamping, 0.01);
  EXPECT_EQ(p.activeForceWidthScale, 1.4);
  EXPECT_EQ(p.passiveFiberStrainAtOneNormForce, 0.5);
  EXPECT_EQ(p.tendonStrainAtOneNormForce, 0.06);
  EXPECT_EQ(p.activationDynamicsSmoothing, 10);
  EXPECT_TRUE(p.ignorePassiveFiberForce);
  EXPECT_EQ(p.tendonDynamicsMode, TendonDynamicsMode::Implicit);

  m.degroote.tendonComplianceDynamicsMode = "sideways";
  try {
    convertToDeGrooteFregly2016(m);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "muscle 'soleus_r': tendon_compliance_dynamics_mode must be 'explicit' or "
                 "'implicit' (got 'sideways')");
  }
}

TEST(Conversion, OverridesApplyAfterConversion) {
  MuscleSpec m = commonSpec(MuscleSpec::Type::Millard2012Equilibrium);
  m.fiberDamping = 0.1;
  DeGrooteFregly2016Overrides o;
  o.activeForceWidthScale = 1.5;
  o.fiberDamping = 0.0;
  o.ignorePassiveFiberForce = true;
  o.ignoreTendonCompliance = true;
  o.tendonDynamicsMode = TendonDynamicsMode::Implicit;
  const DeGrooteFregly2016Parameters p = convertToDeGrooteFregly2016(m, o);
  EXPECT_EQ(p.activeForceWidthScale, 1.5);
  EXPECT_EQ(p.fiberDamping, 0.0);
  EXPECT_TRUE(p.ignorePassiveFiberForce);
  EXPECT_TRUE(p.ignoreTendonCompliance);
  EXPECT_EQ(p.tendonDynamicsMode, TendonDynamicsMode::Implicit);
  // Unset overrides leave the converted values alone.
  m.ignoreTendonCompliance = true;
  const DeGrooteFregly2016Parameters q = convertToDeGrooteFregly2016(m, {});
  EXPECT_TRUE(q.ignoreTendonCompliance);
  EXPECT_EQ(q.fiberDamping, 0.1);
  DeGrooteFregly2016Overrides compliant;
  compliant.ignoreTendonCompliance = false;
  EXPECT_FALSE(convertToDeGrooteFregly2016(m, compliant).ignoreTendonCompliance);
}

}  // namespace
}  // namespace musco

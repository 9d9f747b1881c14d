// min_control of muscles as OpenSim's constructors set it: Millard2012EquilibriumMuscle and
// Thelen2003Muscle take the *default* minimum_activation (0.01), whatever the file's
// minimum_activation; DeGrooteFregly2016Muscle keeps Muscle's 0; a written min_control wins.
#include <gtest/gtest.h>

#include "io/osim_reader.hpp"
#include "osim_test_util.hpp"
#include "osim_tiny_model.hpp"

namespace musco {
namespace {

double minControlOf(const std::string& tag, const std::string& extra) {
  std::string text = test::kTinyModel;
  const std::string open = "<Millard2012EquilibriumMuscle name=\"m\">";
  const std::string close = "</Millard2012EquilibriumMuscle>";
  text.replace(text.find(close), close.size(), "</" + tag + ">");
  text.replace(text.find(open), open.size(), "<" + tag + " name=\"m\">" + extra);
  const ModelSpec spec = readOsimString(text, "tiny.osim");
  EXPECT_EQ(spec.muscles.size(), 1u);
  return spec.muscles.at(0).minControl;
}

TEST(OsimMuscleDefaults, MinControlFollowsOpenSimsConstructors) {
  EXPECT_EQ(minControlOf("Millard2012EquilibriumMuscle", ""), 0.01);
  EXPECT_EQ(minControlOf("Thelen2003Muscle", ""), 0.01);
  EXPECT_EQ(minControlOf("DeGrooteFregly2016Muscle", ""), 0.0);
  // The constructor runs before the file's minimum_activation is read.
  EXPECT_EQ(
      minControlOf("Millard2012EquilibriumMuscle", "<minimum_activation>0.05</minimum_activation>"),
      0.01);
  EXPECT_EQ(minControlOf("Thelen2003Muscle", "<min_control>0.2</min_control>"), 0.2);
  EXPECT_EQ(minControlOf("Millard2012EquilibriumMuscle", "<min_control>0</min_control>"), 0.0);
}

TEST(OsimMuscleDefaults, BundledModelsWithoutMinControlGetOpenSimsFloor) {
  for (const char* model :
       {"models/rajagopal80/subject_walk_armless.osim", "models/gait10dof18musc/subject01.osim"}) {
    const ModelSpec spec = readOsim(test::samplePath(model));
    for (const MuscleSpec& m : spec.muscles)
      EXPECT_EQ(m.minControl, 0.01) << model << " " << m.name;
  }
}

}  // namespace
}  // namespace musco

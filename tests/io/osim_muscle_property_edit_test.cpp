// io/osim_muscle_property_edit: the calibrated model differs from its input only in the values
// estimated, and reads back with them.
#include "io/osim_muscle_property_edit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "io/osim_reader.hpp"

namespace musco {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

const MuscleSpec& muscleOf(const ModelSpec& spec, const std::string& name) {
  for (const MuscleSpec& m : spec.muscles)
    if (m.name == name) return m;
  throw Error("no muscle " + name);
}

TEST(OsimMusclePropertyEdit, ChangesOnlyTheEditedValuesOfAMillardModel) {
  const std::string file = std::string(MUSCO_SOURCE_DIR) + "/models/gait10dof18musc/subject01.osim";
  const std::string text = readText(file);
  const std::vector<MusclePropertyEdit> edits = {
      {"soleus_r", MuscleProperty::OptimalFiberLength, 0.0575},
      {"soleus_r", MuscleProperty::TendonSlackLength, 0.2464},
      {"vasti_r", MuscleProperty::TendonStrainAtOneNormForce, 0.06},
      {"tib_ant_l", MuscleProperty::TendonSlackLength, 0.2301}};
  const std::string edited = editMuscleProperties(text, file, edits);
  // The model's TendonForceLengthCurves hold only a comment: the strain is inserted, on a line
  // of its own inside vasti_r's curve; the three other values are replaced in place.
  std::vector<std::string> before = lines(text), after = lines(edited);
  ASSERT_EQ(after.size(), before.size() + 1);
  const auto inserted =
      std::find(after.begin(), after.end(),
                "\t\t\t\t\t\t<strain_at_one_norm_force>0.06</strain_at_one_norm_force>");
  ASSERT_NE(inserted, after.end());
  EXPECT_NE(inserted[-1].find("<TendonForceLengthCurve name=\"vasti_r_TendonForceLengthCurve\">"),
            std::string::npos);
  after.erase(inserted);
  int changed = 0;
  for (size_t i = 0; i < before.size(); ++i)
    if (before[i] != after[i]) {
      ++changed;
      // Only the number between the tags differs: same indentation and tag.
      EXPECT_EQ(before[i].substr(0, before[i].find('>')), after[i].substr(0, after[i].find('>')));
    }
  EXPECT_EQ(changed, 3);
  const ModelSpec original = readOsimString(text, file), spec = readOsimString(edited, file);
  EXPECT_EQ(muscleOf(spec, "soleus_r").optimalFiberLength, 0.0575);
  EXPECT_EQ(muscleOf(spec, "soleus_r").tendonSlackLength, 0.2464);
  EXPECT_EQ(muscleOf(spec, "vasti_r").millard.tendonStrainAtOneNormForce, 0.06);
  EXPECT_EQ(muscleOf(spec, "tib_ant_l").tendonSlackLength, 0.2301);
  EXPECT_EQ(muscleOf(spec, "soleus_l").optimalFiberLength,
            muscleOf(original, "soleus_l").optimalFiberLength);
}

// A property the file leaves at OpenSim's default is inserted; the type decides the strain's
// element.
TEST(OsimMusclePropertyEdit, InsertsAbsentPropertiesWhereEachMuscleTypeReadsThem) {
  const std::string text = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
	<Model name="m">
		<ForceSet>
			<objects>
				<DeGrooteFregly2016Muscle name="d">
					<max_isometric_force>500</max_isometric_force>
					<GeometryPath><PathPointSet><objects>
						<PathPoint name="a"><socket_parent_frame>/ground</socket_parent_frame><location>0 0 0</location></PathPoint>
						<PathPoint name="b"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.4 0</location></PathPoint>
					</objects></PathPointSet></GeometryPath>
				</DeGrooteFregly2016Muscle>
				<Thelen2003Muscle name="t">
					<max_isometric_force>400</max_isometric_force>
					<GeometryPath><PathPointSet><objects>
						<PathPoint name="a"><socket_parent_frame>/ground</socket_parent_frame><location>0 0 0</location></PathPoint>
						<PathPoint name="b"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.4 0</location></PathPoint>
					</objects></PathPointSet></GeometryPath>
				</Thelen2003Muscle>
				<Millard2012EquilibriumMuscle name="m">
					<max_isometric_force>300</max_isometric_force>
					<GeometryPath><PathPointSet><objects>
						<PathPoint name="a"><socket_parent_frame>/ground</socket_parent_frame><location>0 0 0</location></PathPoint>
						<PathPoint name="b"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.4 0</location></PathPoint>
					</objects></PathPointSet></GeometryPath>
				</Millard2012EquilibriumMuscle>
			</objects>
		</ForceSet>
	</Model>
</OpenSimDocument>
)";
  const std::string edited =
      editMuscleProperties(text, "inline.osim",
                           {{"d", MuscleProperty::TendonStrainAtOneNormForce, 0.04},
                            {"d", MuscleProperty::OptimalFiberLength, 0.12},
                            {"t", MuscleProperty::TendonStrainAtOneNormForce, 0.045},
                            {"m", MuscleProperty::TendonStrainAtOneNormForce, 0.05}});
  EXPECT_NE(edited.find("\t\t\t\t\t<tendon_strain_at_one_norm_force>0.04</"
                        "tendon_strain_at_one_norm_force>\n"),
            std::string::npos)
      << edited;
  EXPECT_NE(edited.find("<FmaxTendonStrain>0.045</FmaxTendonStrain>"), std::string::npos);
  EXPECT_NE(edited.find("<TendonForceLengthCurve><strain_at_one_norm_force>0.05</"
                        "strain_at_one_norm_force></TendonForceLengthCurve>"),
            std::string::npos);
  // Removing the inserted lines gives back the input byte for byte.
  std::string back;
  for (const std::string& line : lines(edited))
    if (line.find("0.04<") == std::string::npos && line.find("0.12<") == std::string::npos &&
        line.find("0.045<") == std::string::npos && line.find("0.05<") == std::string::npos)
      back += line + "\n";
  EXPECT_EQ(back, text);
  const ModelSpec spec = readOsimString(edited, "inline.osim");
  EXPECT_EQ(muscleOf(spec, "d").degroote.tendonStrainAtOneNormForce, 0.04);
  EXPECT_EQ(muscleOf(spec, "d").optimalFiberLength, 0.12);
  EXPECT_EQ(muscleOf(spec, "t").thelen.fmaxTendonStrain, 0.045);
  EXPECT_EQ(muscleOf(spec, "m").millard.tendonStrainAtOneNormForce, 0.05);
}

TEST(OsimMusclePropertyEdit, NamesAMissingMuscle) {
  const std::string file = std::string(MUSCO_SOURCE_DIR) + "/models/gait10dof18musc/subject01.osim";
  try {
    editMuscleProperties(readText(file), file,
                         {{"solues_r", MuscleProperty::OptimalFiberLength, 1}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no muscle named 'solues_r'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace musco

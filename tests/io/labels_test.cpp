#include "io/labels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <set>

#include "io/table_reader.hpp"
#include "io_test_util.hpp"

namespace musco {
namespace {

Table tableWithLabels(std::vector<std::string> labels) {
  Table t;
  t.sourceFile = "labels.sto";
  t.labels = std::move(labels);
  t.time = {0.0, 1.0};
  t.data = Eigen::MatrixXd::Constant(2, static_cast<Eigen::Index>(t.labels.size()), 90.0);
  return t;
}

TEST(Labels, ParseLabel) {
  const ParsedLabel a = parseLabel("/forceset/soleus_r|length");
  EXPECT_EQ(a.path, (std::vector<std::string>{"forceset", "soleus_r"}));
  EXPECT_EQ(a.output, "length");
  const ParsedLabel b = parseLabel("/jointset/hip_r/hip_flexion_r/value");
  EXPECT_EQ(b.path, (std::vector<std::string>{"jointset", "hip_r", "hip_flexion_r", "value"}));
  EXPECT_EQ(b.output, "");
  EXPECT_EQ(parseLabel("hip_flexion_r").path, std::vector<std::string>{"hip_flexion_r"});
}

TEST(Labels, CoordinateNameCandidatesFollowOpenSimOrder) {
  EXPECT_EQ(
      coordinateNameCandidates("/jointset/hip_r/hip_flexion_r/value"),
      (std::vector<std::string>{"/jointset/hip_r/hip_flexion_r/value", "value", "hip_flexion_r"}));
  EXPECT_EQ(coordinateNameCandidates("knee_angle_r"), std::vector<std::string>{"knee_angle_r"});
}

TEST(Labels, CoordinateValueColumns) {
  EXPECT_TRUE(isCoordinateValueLabel("hip_flexion_r", "hip_flexion_r"));
  EXPECT_TRUE(isCoordinateValueLabel("/jointset/hip_r/hip_flexion_r/value", "hip_flexion_r"));
  EXPECT_TRUE(isCoordinateValueLabel("/jointset/hip_r/hip_flexion_r|value", "hip_flexion_r"));
  EXPECT_FALSE(isCoordinateValueLabel("/jointset/hip_r/hip_flexion_r/speed", "hip_flexion_r"));
  EXPECT_FALSE(isCoordinateValueLabel("/jointset/hip_r/hip_flexion_l/value", "hip_flexion_r"));
  EXPECT_FALSE(isCoordinateValueLabel("hip_flexion_r_moment", "hip_flexion_r"));

  const Table paths = tableWithLabels(
      {"/jointset/hip_r/hip_flexion_r/speed", "/jointset/hip_r/hip_flexion_r/value"});
  EXPECT_EQ(findCoordinateColumn(paths, "hip_flexion_r").value_or(-1), 1);
  EXPECT_FALSE(findCoordinateColumn(paths, "knee_angle_r"));

  const Table both = tableWithLabels({"/jointset/hip_r/hip_flexion_r/value", "hip_flexion_r"});
  EXPECT_EQ(findCoordinateColumn(both, "hip_flexion_r").value_or(-1), 1);  // exact label wins

  const Table twice =
      tableWithLabels({"/jointset/hip_r/hip_flexion_r/value", "/other/hip_flexion_r/value"});
  EXPECT_INPUT_ERROR(findCoordinateColumn(twice, "hip_flexion_r"),
                     {"labels.sto", "'/jointset/hip_r/hip_flexion_r/value'",
                      "'/other/hip_flexion_r/value'", "expected exactly one"});
}

TEST(Labels, MuscleColumns) {
  EXPECT_TRUE(isComponentOutputLabel("/forceset/soleus_r/activation", "soleus_r", "activation"));
  EXPECT_TRUE(isComponentOutputLabel("/forceset/soleus_r|length", "soleus_r", "length"));
  EXPECT_FALSE(isComponentOutputLabel("/forceset/soleus_r|length", "soleus_r", "activation"));
  EXPECT_FALSE(isComponentOutputLabel("/forceset/soleus_l|length", "soleus_r", "length"));
  EXPECT_FALSE(isComponentOutputLabel("soleus_r", "soleus_r", "activation"));
  EXPECT_TRUE(isComponentOutputLabel("soleus_r", "soleus_r", "activation", true));

  const Table so = readTable(
      test::sourcePath("data/gait10dof18musc/reference/static_optimization/"
                       "std_walk_subject01_ankle_spring_StaticOptimization_activation.sto"));
  EXPECT_EQ(findComponentOutputColumn(so, "soleus_r", "activation", true).value_or(-1),
            so.findColumn("soleus_r").value_or(-2));
  const Table lengths = readTable(
      test::sourcePath("data/rajagopal18/reference/"
                       "std_testGeometryPathWrapping_subject_walk_armless_muscle_lengths.sto"));
  const auto soleus = findComponentOutputColumn(lengths, "soleus_r", "length");
  ASSERT_TRUE(soleus);
  EXPECT_EQ(lengths.labels[static_cast<size_t>(*soleus)], "/forceset/soleus_r|length");
}

TEST(Labels, DegreesConvertOnlyRotationalCoordinates) {
  Table t = tableWithLabels(
      {"/jointset/hip_r/hip_flexion_r/value", "/jointset/hip_r/hip_flexion_r/speed", "pelvis_tx",
       "/jointset/ground_pelvis/pelvis_ty/value", "knee_angle_r", "/forceset/soleus_r/activation"});
  t.inDegrees = true;
  const std::set<std::string> rotational = {"hip_flexion_r", "knee_angle_r"};
  const auto isRotational = [&](const std::string& n) { return rotational.count(n) > 0; };
  EXPECT_EQ(convertDegreesToRadians(t, isRotational), 3);
  EXPECT_FALSE(t.inDegrees);
  EXPECT_DOUBLE_EQ(t.data(0, 0), M_PI / 2);
  EXPECT_DOUBLE_EQ(t.data(1, 1), M_PI / 2);
  EXPECT_EQ(t.data(0, 2), 90.0);
  EXPECT_EQ(t.data(0, 3), 90.0);
  EXPECT_DOUBLE_EQ(t.data(0, 4), M_PI / 2);
  EXPECT_EQ(t.data(0, 5), 90.0);
  EXPECT_EQ(convertDegreesToRadians(t, isRotational), 0);  // already radians: no-op
  EXPECT_DOUBLE_EQ(t.data(0, 0), M_PI / 2);
}

TEST(Labels, DegreesOnASampleStateFile) {
  const std::string path = test::sourcePath(
      "data/gait10dof18musc/reference/muscle_lengths/"
      "walk_gait1018_state_reference.mot");
  const Table original = readTable(path);
  Table t = original;
  ASSERT_TRUE(t.inDegrees);
  const auto isRotational = [](const std::string& n) {
    return n != "pelvis_tx" && n != "pelvis_ty" && n.find('/') == std::string::npos && n != "value";
  };
  EXPECT_EQ(convertDegreesToRadians(t, isRotational), t.numColumns() - 2);
  const Eigen::Index hip = *findCoordinateColumn(t, "hip_flexion_r");
  const Eigen::Index tx = *findCoordinateColumn(t, "pelvis_tx");
  const double maxDiff =
      (t.data.col(hip) - original.data.col(hip) * (M_PI / 180.0)).cwiseAbs().maxCoeff();
  std::cout << "hip_flexion_r max |rad - deg*pi/180| = " << maxDiff << "\n";
  EXPECT_EQ(maxDiff, 0.0);
  EXPECT_TRUE(t.data.col(tx) == original.data.col(tx));
}

}  // namespace
}  // namespace musco

#include "io/file_kind.hpp"

#include <gtest/gtest.h>

#include "io_test_util.hpp"

namespace musco {
namespace {

TEST(FileKind, JudgedByContent) {
  EXPECT_EQ(detectFileKind(test::sourcePath("data/gait10dof18musc/subject01_walk_IK.mot")),
            FileKind::Table);
  EXPECT_EQ(detectFileKind(test::sourcePath("data/rajagopal80/grf_walk.xml")),
            FileKind::ExternalLoads);
  EXPECT_EQ(detectFileKind(test::sourcePath("models/gait10dof18musc/gait10dof18musc.osim")),
            FileKind::Model);
  EXPECT_EQ(detectFileKind(test::sourcePath(
                "data/rajagopal80_fbp/subject_walk_scaled_FunctionBasedPathSet.xml")),
            FileKind::FunctionBasedPathSet);
  std::string element;
  EXPECT_EQ(detectFileKind(test::sourcePath("data/gait10dof18musc/reference/"
                                            "static_optimization/gait10dof_Actuators_weak.xml"),
                           &element),
            FileKind::OtherXml);
  std::cout << "actuators file element: " << element << "\n";
  EXPECT_FALSE(element.empty());

  test::TempDir dir;
  EXPECT_EQ(detectFileKind(dir.write("loads.sto", "  \n<ExternalLoads name=\"x\"/>\n")),
            FileKind::ExternalLoads);
  EXPECT_EQ(detectFileKind(dir.write("model.xml", "<OpenSimDocument><Model/></OpenSimDocument>")),
            FileKind::Model);
  EXPECT_EQ(detectFileKind(dir.write("t.xml", "version=1\nendheader\n")), FileKind::Table);
  EXPECT_INPUT_ERROR(detectFileKind(dir.write("empty.sto", " \n")), {"empty.sto", "empty"});
  EXPECT_INPUT_ERROR(detectFileKind(dir.write("bad.xml", "<a>\n<b>\n</a>")),
                     {"bad.xml:3:", "malformed XML"});
  EXPECT_INPUT_ERROR(detectFileKind(dir.file("none")), {"none", "file not found"});
}

}  // namespace
}  // namespace musco

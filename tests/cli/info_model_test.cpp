// `musco info MODEL.osim` on every sample model: exit 0 and section counts that agree with an
// independent text count of the file (muscles, wrap cylinders), plus the skipped list.
#include <gtest/gtest.h>

#include <regex>

#include "run_musco.hpp"

namespace musco {
namespace {

int countOccurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

/// The number in "<section> (<n>" at the start of a line of the summary, or -1.
int sectionCount(const std::string& summary, const std::string& section) {
  const std::regex pattern("(^|\n)" + section + " \\((\\d+)");
  std::smatch m;
  return std::regex_search(summary, m, pattern) ? std::stoi(m[2]) : -1;
}

TEST(InfoModel, EverySampleModelListsItsMusclesAndWraps) {
  const std::vector<std::string> models = {"models/gait10dof18musc/gait10dof18musc.osim",
                                           "models/gait10dof18musc/subject01.osim",
                                           "models/rajagopal18/subject_walk_armless_18musc.osim",
                                           "models/rajagopal80/subject_walk_armless.osim"};
  for (const std::string& model : models) {
    SCOPED_TRACE(model);
    std::string xml = test::slurp(test::sourcePath(model));
    // The 3.x <defaults> block holds templates named "default", not model components.
    const size_t defaultsEnd = xml.find("</defaults>");
    if (defaultsEnd != std::string::npos) xml = xml.substr(defaultsEnd);
    const test::MuscoRun run = test::runMusco("info " + test::sourcePath(model));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const int muscles = countOccurrences(xml, "<Millard2012EquilibriumMuscle ") +
                        countOccurrences(xml, "<Thelen2003Muscle ") +
                        countOccurrences(xml, "<DeGrooteFregly2016Muscle ");
    EXPECT_EQ(sectionCount(run.out, "Muscles"), muscles) << run.out;
    EXPECT_EQ(countOccurrences(run.out, "WrapCylinder"), countOccurrences(xml, "<WrapCylinder "))
        << run.out;
    EXPECT_GT(sectionCount(run.out, "Bodies"), 1);
    EXPECT_GT(sectionCount(run.out, "Coordinates"), 0);
    EXPECT_NE(run.out.find("Skipped"), std::string::npos);
  }
}

TEST(InfoModel, MalformedModelIsABadInputError) {
  test::TempDir dir;
  const std::string path =
      dir.write("broken.osim", "<OpenSimDocument><Model name=\"x\">\n<BodySet>");
  const test::MuscoRun run = test::runMusco("info " + path);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("broken.osim"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace musco

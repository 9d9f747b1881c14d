// `musco calibrate` end to end on the bundled example manifest: the calibrated model loads in
// `musco info`, differs from its input only on the estimated properties' lines, the estimates
// table has one row per parameter, and the command warns that without EMG the estimates only
// lower the effort.
#include <gtest/gtest.h>

#include <sstream>

#include "../cli/run_musco.hpp"

namespace musco {
namespace {

std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(CalibrateCommand, WritesAModelThatDiffersOnlyInTheEstimates) {
  test::TempDir dir;
  const std::string source = MUSCO_SOURCE_DIR;
  const test::MuscoRun run =
      test::runMusco("calibrate " + source + "/examples/gait10dof18musc_calibrate.toml" +
                     " --output-model " + dir.file("calibrated.osim") + " --solutions " +
                     dir.path().string() + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.err.find("no trial has EMG"), std::string::npos) << run.err;
  EXPECT_EQ(test::runMusco("info " + dir.file("calibrated.osim")).exitCode, 0);

  const std::vector<std::string> input =
      linesOf(test::slurp(source + "/models/gait10dof18musc/subject01.osim"));
  const std::vector<std::string> output = linesOf(test::slurp(dir.file("calibrated.osim")));
  ASSERT_EQ(input.size(), output.size());  // λo and λs only: replaced in place
  int changed = 0;
  for (size_t i = 0; i < input.size(); ++i)
    if (input[i] != output[i]) {
      ++changed;
      const bool estimated = input[i].find("<optimal_fiber_length>") != std::string::npos ||
                             input[i].find("<tendon_slack_length>") != std::string::npos;
      EXPECT_TRUE(estimated) << "line " << i + 1 << " changed: " << input[i];
    }
  EXPECT_GT(changed, 0);
  EXPECT_LE(changed, 18);  // 9 muscles × 2 properties

  const std::vector<std::string> table = linesOf(test::slurp(dir.file("calibrated_estimates.tsv")));
  ASSERT_EQ(table.size(), 19u);  // header + 18 parameters
  EXPECT_EQ(table[0].substr(0, 26), "muscle\tparameter\tnominal\te");
  for (const char* trial : {"first_half.sto", "second_half.sto"})
    EXPECT_FALSE(test::slurp(dir.file(trial)).empty()) << trial;
}

}  // namespace
}  // namespace musco

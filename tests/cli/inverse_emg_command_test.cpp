// `musco inverse --emg` end to end (docs/emg.md): the example setup file with its [emg-map]
// table solves on a short window, prints per channel the scale factor and both correlations
// (--emg-compare), and writes the scale factors in the solution's header and as columns; bad
// EMG input exits 2 naming what is wrong, with nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/table_reader.hpp"
#include "run_musco.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::sourcePath;
using test::TempDir;

const std::string kSetup = sourcePath("examples/rajagopal80_emg_inverse.toml");

TEST(InverseEmgCommand, SetupFileTracksTheEmgAndWritesTheScaleFactors) {
  TempDir dir;
  const std::string solution = dir.file("sol.sto");
  const MuscoRun run =
      runMusco("inverse " + kSetup + " --t1 1.05 --output " + solution + " --emg-compare --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("objective_emg_tracking"), std::string::npos);
  EXPECT_NE(run.out.find("gastrocnemius        (gasmed_r+gaslat_r)"), std::string::npos);
  EXPECT_NE(run.out.find("least effort r ="), std::string::npos);
  const Table sol = readTable(solution);
  EXPECT_EQ(sol.metadataValue("num_parameters").value_or(""), "10");
  const std::optional<std::string> scale = sol.metadataValue("emg_scale_soleus");
  ASSERT_TRUE(scale);
  const double s = std::stod(*scale);
  EXPECT_GE(s, 0.01);
  EXPECT_LE(s, 1.0);
  ASSERT_TRUE(sol.findColumn("emg_scale_soleus"));
  EXPECT_DOUBLE_EQ(sol.column("emg_scale_soleus")[0], s);
}

void expectRefused(const std::string& options, const std::string& message) {
  TempDir dir;
  const std::string output = dir.file("sol.sto");
  const MuscoRun run = runMusco("inverse " + kSetup + " --output " + output + " " + options);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
}

TEST(InverseEmgCommand, BadEmgInputExitsTwoNamingTheProblem) {
  expectRefused("--emg-map soleus=solues_r", "names muscle 'solues_r'");
  expectRefused("--emg-map solius=soleus_r", "column 'solius'");
  expectRefused("--emg-map soleus", "expected CHANNEL=MUSCLE");
  expectRefused("--emg-mode both", "--emg-mode: expected track or bound");
  expectRefused("--emg-scale-bounds 1,0.5", "--emg-scale-bounds 1,0.5");
  expectRefused("--emg-weight 0", "--emg-weight 0");
  expectRefused("--emg-filter 0", "--emg-filter 0");
}

TEST(InverseEmgCommand, EmgShorterThanTheWindowIsRefused) {
  // An EMG table that ends at 1.0 s, before the window's end.
  TempDir dir;
  const Table full = readTable(sourcePath("data/rajagopal80/electromyography.sto"));
  std::string text =
      "Electromyography\nversion=1\nnRows=0\nnColumns=11\ninDegrees=no\nendheader\ntime";
  for (const std::string& l : full.labels) text += "\t" + l;
  text += "\n";
  for (Eigen::Index k = 0; k < full.numRows() && full.time[k] <= 1.0; k += 20) {
    text += std::to_string(full.time[k]);
    for (Eigen::Index j = 0; j < full.numColumns(); ++j)
      text += "\t" + std::to_string(full.data(k, j));
    text += "\n";
  }
  const std::string emg = dir.write("short_emg.sto", text);
  expectRefused("--emg " + emg, "the EMG covers [0, 1");
}

}  // namespace
}  // namespace musco

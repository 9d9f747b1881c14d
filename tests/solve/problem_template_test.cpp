// `musco solve --write-setup`: the problem-file template reads back as the reader's defaults, and
// filled in with the swing-up example's own keys it solves to the example's solution bit for bit
// (so every default it writes is the one the reader applies when the key is absent).
#include "solve/problem_template.hpp"

#include <gtest/gtest.h>

#include "../cli/run_musco.hpp"
#include "io/table_reader.hpp"
#include "solve/problem_file.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::slurp;
using test::TempDir;

const std::string kModel = std::string(MUSCO_SOURCE_DIR) + "/models/pendulum/single_pendulum.osim";

void replaceOnce(std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "template lacks: " << from;
  text.replace(at, from.size(), to);
}

TEST(ProblemTemplate, ReadsBackAsTheDefaults) {
  TempDir dir;
  const ProblemFile read = readProblemFile(dir.write("p.toml", problemFileTemplate(kModel)));
  const ProblemFile d;
  EXPECT_EQ(read.model, kModel);
  EXPECT_TRUE(read.weld.empty());
  EXPECT_TRUE(read.actuators.empty());
  EXPECT_FALSE(read.reserves || read.reserveBound);
  EXPECT_EQ(read.removeMuscles, d.removeMuscles);
  EXPECT_EQ(read.tendon, d.tendon);
  EXPECT_EQ(read.ignorePassive, d.ignorePassive);
  EXPECT_EQ(read.dynamicsMode, d.dynamicsMode);
  EXPECT_EQ(read.transcription.scheme, d.transcription.scheme);
  EXPECT_EQ(read.transcription.meshInterval, d.transcription.meshInterval);
  EXPECT_EQ(read.transcription.numIntervals, d.transcription.numIntervals);
  EXPECT_EQ(read.transcription.threads, d.transcription.threads);
  EXPECT_EQ(read.initialTime, d.initialTime);
  EXPECT_EQ(read.finalTime, d.finalTime);
  EXPECT_FALSE(read.finalTimeBounds);
  EXPECT_TRUE(read.bounds.empty() && read.goals.empty() && read.parameters.empty() &&
              read.constraints.empty() && read.pathConstraints.empty());
  EXPECT_TRUE(read.guessFile.empty());
  EXPECT_EQ(read.tolerance, d.tolerance);
  EXPECT_EQ(read.constraintTolerance, d.constraintTolerance);
  EXPECT_EQ(read.maxIterations, d.maxIterations);
  EXPECT_EQ(read.maxTime, d.maxTime);
  EXPECT_EQ(read.hessian, d.hessian);
  EXPECT_TRUE(read.output.empty());
}

TEST(ProblemTemplate, FilledInItSolvesAsTheExample) {
  TempDir dir;
  const std::string path = dir.file("template.toml");
  const MuscoRun written = runMusco("solve --write-setup " + path);
  ASSERT_EQ(written.exitCode, 0) << written.err;
  std::string text = slurp(path);
  // The example's own keys (examples/pendulum_swing_up_solve.toml); nothing else is changed.
  replaceOnce(text, "file = \"model.osim\"", "file = \"" + kModel + "\"");
  replaceOnce(text, "mesh-interval = 0.02\n# num-intervals = 50", "num-intervals = 30");
  replaceOnce(text, "final = 1\n", "final = 2\n");
  replaceOnce(text, "[bounds]\n",
              "[bounds]\n"
              "\"/jointset/pin/theta/value\" = { bounds = [-10, 10], initial = 0, final = "
              "3.141592653589793 }\n"
              "\"/jointset/pin/theta/speed\" = { bounds = [-50, 50], initial = 0, final = 0 }\n"
              "\"/forceset/tau\" = [-1, 1]\n");
  replaceOnce(text, "# [goals.effort]\n# type = \"control-effort\"\n# weight = 1",
              "[goals.effort]\ntype = \"control-effort\"\nweight = 1");
  replaceOnce(text, "tolerance = 0.0001\n", "tolerance = 1e-6\n");
  replaceOnce(text, "constraint-tolerance = 0.0001", "constraint-tolerance = 1e-8");
  replaceOnce(text, "hessian = \"limited-memory\"", "hessian = \"exact\"");
  const std::string filled = dir.write("filled.toml", text);

  const std::string mine = dir.file("mine.sto"), example = dir.file("example.sto");
  const MuscoRun a = runMusco("solve " + filled + " --output " + mine + " --quiet");
  ASSERT_EQ(a.exitCode, 0) << a.err;
  const MuscoRun b =
      runMusco("solve " + std::string(MUSCO_SOURCE_DIR) +
               "/examples/pendulum_swing_up_solve.toml --output " + example + " --quiet");
  ASSERT_EQ(b.exitCode, 0) << b.err;
  const Table x = readTable(mine), y = readTable(example);
  ASSERT_EQ(x.labels, y.labels);
  ASSERT_EQ(x.numRows(), y.numRows());
  for (int r = 0; r < x.numRows(); ++r)
    for (int j = 0; j < x.numColumns(); ++j) ASSERT_EQ(x.data(r, j), y.data(r, j));
  EXPECT_EQ(x.metadataValue("objective"), y.metadataValue("objective"));
  EXPECT_EQ(x.metadataValue("num_iterations"), y.metadataValue("num_iterations"));
}

}  // namespace
}  // namespace musco

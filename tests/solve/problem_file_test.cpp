// Bad problem files for `musco solve`: exit 2, a message naming the file, line and key, and
// nothing written.
#include <gtest/gtest.h>

#include <filesystem>

#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::swingUpProblem;
using test::TempDir;

/// Replaces the first `from` in `text` by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void expectRefused(const std::string& problemText, const std::vector<std::string>& expected) {
  TempDir dir;
  const std::string problem = dir.write("bad.toml", problemText);
  const std::string output = dir.file("sol.sto");
  const MuscoRun run = runMusco("solve " + problem + " --output " + output + " --quiet");
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  for (const std::string& text : expected)
    EXPECT_NE(run.err.find(text), std::string::npos) << "expected '" << text << "' in:\n"
                                                     << run.err;
  EXPECT_FALSE(std::filesystem::exists(output));
  EXPECT_EQ(dir.entries().size(), 1u);  // only the problem file
}

TEST(SolveProblemFile, UnknownKeyIsNamedWithItsLine) {
  expectRefused(replaced(swingUpProblem(), "tolerance = 1e-6", "tolerence = 1e-6"),
                {"bad.toml:", "key 'solver.tolerence': unknown key", "tolerance"});
  expectRefused(swingUpProblem() + "\n[outputs]\nsolution = \"x.sto\"\n",
                {"key 'outputs': unknown key"});
}

TEST(SolveProblemFile, UnknownCoordinatePathIsNamed) {
  expectRefused(replaced(swingUpProblem(), "/jointset/pin/theta/speed", "/jointset/pin/phi/speed"),
                {"bad.toml:", "key 'bounds.\"/jointset/pin/phi/speed\"'",
                 "names no variable of the problem", "/jointset/pin/theta/value"});
}

TEST(SolveProblemFile, BadBoundsAreRefused) {
  expectRefused(replaced(swingUpProblem(), "bounds = [-1, 1]", "bounds = [1, -1]"),
                {"key 'bounds.\"/forceset/tau\".bounds'", "lower <= upper"});
  expectRefused(replaced(swingUpProblem(), "bounds = [-1, 1]", "bounds = [-1, 0, 1]"),
                {"key 'bounds.\"/forceset/tau\".bounds'"});
  expectRefused(swingUpProblem("final = [2, 1]"), {"key 'time.final'"});
  expectRefused(swingUpProblem("final = -1"), {"key 'time.final'", "must exceed"});
}

TEST(SolveProblemFile, UnknownDynamicsModeIsRefused) {
  expectRefused(swingUpProblem() + "\n[dynamics]\nmode = \"semi-implicit\"\n",
                {"key 'dynamics.mode'", "expected 'explicit' or 'implicit'"});
}

TEST(SolveProblemFile, OtherMistakesNameTheirKey) {
  expectRefused(replaced(swingUpProblem(), "\"control-effort\"", "\"effort\""),
                {"key 'goals.effort.type'",
                 "control-effort, final-time, state-tracking, periodicity", "got 'effort'"});
  expectRefused(replaced(swingUpProblem(), "num-intervals = 30", "num-intervals = 0"),
                {"key 'transcription.num-intervals'"});
  expectRefused(replaced(swingUpProblem(), "hessian = \"exact\"", "hessian = \"bfgs\""),
                {"key 'solver.hessian'"});
  // [solver] ipopt-option: NAME=VALUE entries Ipopt takes, checked where they are written.
  expectRefused(swingUpProblem() + "ipopt-option = [\"mu_init\"]\n",
                {"bad.toml:", "key 'solver.ipopt-option'", "expected NAME=VALUE", "'mu_init'"});
  expectRefused(swingUpProblem() + "ipopt-option = \"mu_inti=0.1\"\n",
                {"key 'solver.ipopt-option'", "'mu_inti=0.1'", "no option of that name"});
  expectRefused(swingUpProblem() + "ipopt-option = [\"max_iter=2.5\"]\n",
                {"key 'solver.ipopt-option'", "expected an integer"});
  expectRefused(swingUpProblem() + "ipopt-option = [\"mu_init=-1\"]\n",
                {"key 'solver.ipopt-option'", "Ipopt refused the value"});
  expectRefused(swingUpProblem() + "ipopt-option = [\"linear_solver=ma27\"]\n",
                {"key 'solver.ipopt-option'", "only the mumps linear solver"});
  expectRefused(swingUpProblem() + "ipopt-option = [1]\n",
                {"key 'solver.ipopt-option'", "expected a string or an array of strings"});
  expectRefused(swingUpProblem("final = 2",
                               "[goals.effort]\ntype = \"control-effort\"\n"
                               "weights = { \"/forceset/tau2\" = 1 }\n"),
                {"key 'goals.effort.weights'", "/forceset/tau2", "names no control"});
  expectRefused("[model]\nfile = \"" + test::pendulumModel() + "\"\n", {"[time] is required"});
  expectRefused("not toml = = 1\n", {"bad.toml:1:", "invalid TOML"});
  // State tracking with a free final time; final-time's endpoint form with a fixed one.
  expectRefused(swingUpProblem("final = [1, 3]",
                               "[goals.track]\ntype = \"state-tracking\"\nreference = \"r.sto\"\n"),
                {"key 'goals.track'", "fixed final time"});
  expectRefused(swingUpProblem("final = 2",
                               "[goals.effort]\ntype = \"control-effort\"\n[goals.t]\n"
                               "type = \"final-time\"\nmode = \"endpoint-constraint\"\n"
                               "bounds = [1, 2]\n"),
                {"key 'goals.t'", "needs a free final time"});
}

TEST(SolveProblemFile, AModelWithNothingToSolveForIsRefused) {
  expectRefused(replaced(swingUpProblem(), "[transcription]", "weld = \"pin\"\n\n[transcription]"),
                {"single_pendulum.osim", "no unlocked, independent coordinate"});
}

TEST(SolveProblemFile, AnOutputInAMissingFolderFailsBeforeSolving) {
  TempDir dir;
  const MuscoRun run = runMusco("solve " + dir.write("p.toml", swingUpProblem()) + " --output " +
                                dir.file("missing/sol.sto") + " --quiet");
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("does not exist"), std::string::npos) << run.err;
  EXPECT_EQ(run.out.find("ipopt"), std::string::npos) << run.out;  // no solve ran
}

TEST(SolveProblemFile, APrescribedCoordinateIsRefused) {
  TempDir dir;
  std::string osim = test::slurp(test::pendulumModel());
  osim.replace(osim.find("<prescribed>false</prescribed>"), 30,
               "<prescribed_function><Constant><value>0</value></Constant></prescribed_function>"
               "<prescribed>true</prescribed>");
  const std::string model = dir.write("prescribed.osim", osim);
  std::string text = swingUpProblem();
  text.replace(text.find(test::pendulumModel()), test::pendulumModel().size(), model);
  expectRefused(text, {"prescribed.osim", "coordinate 'theta'", "prescribed coordinates"});
}

TEST(SolveProblemFile, AnUnknownTendonChoiceIsRefused) {
  const std::string model = test::sourcePath("models/hanging_mass/hanging_mass.osim");
  const std::string text = "[model]\nfile = \"" + model +
                           "\"\ntendon = \"elastic\"\n[time]\nfinal = 1\n[goals.effort]\n"
                           "type = \"control-effort\"\n";
  expectRefused(text, {"tendon", "'model', 'rigid' or 'compliant'", "elastic"});
}

TEST(SolveProblemFile, BadGoalsOfTheCatalogueAreNamed) {
  const std::string effort = "[goals.effort]\ntype = \"control-effort\"\n";
  expectRefused(swingUpProblem("final = 2", effort + "[goals.p]\ntype = \"periodicity\"\n"),
                {"key 'goals.p.variables'", "needs variables"});
  expectRefused(swingUpProblem("final = 2", effort + "[goals.p]\ntype = \"periodicity\"\n"
                                                     "variables = [\"/jointset/pin/phi/speed\"]\n"),
                {"key 'goals.p.variables'", "'/jointset/pin/phi/speed' is no state or control",
                 "/jointset/pin/theta/speed"});
  expectRefused(swingUpProblem("final = 2", effort + "[goals.p]\ntype = \"periodicity\"\n"
                                                     "pairs = [{ final = \"/forceset/tau\" }]\n"),
                {"key 'goals.p.pairs[0].initial'", "required"});
  expectRefused(swingUpProblem("final = 2", effort + "[goals.p]\ntype = \"periodicity\"\n"
                                                     "variables = \"/forceset/tau\"\nweight = 2\n"),
                {"key 'goals.p.weight'", "no weight"});
  expectRefused(
      swingUpProblem("final = 2", effort + "[goals.s]\ntype = \"average-speed\"\n"
                                           "coordinate = \"/jointset/pin/phi\"\nspeed = 1\n"),
      {"key 'goals.s'", "coordinate '/jointset/pin/phi' has no value state"});
  expectRefused(swingUpProblem("final = 2", effort + "[goals.s]\ntype = \"average-speed\"\n"
                                                     "coordinate = \"/jointset/pin/theta\"\n"),
                {"key 'goals.s.speed'", "required"});
  expectRefused(swingUpProblem("final = 2", effort + "[goals.e]\ntype = \"control-effort\"\n"
                                                     "mode = \"endpoint-constraint\"\n"),
                {"key 'goals.e.mode'", "only final-time, periodicity and average-speed"});
  expectRefused(swingUpProblem("final = 2",
                               "[goals.q]\ntype = \"sum-squared-states\"\n"
                               "weights = { \"/forceset/tau\" = 1 }\n"),
                {"key 'goals.q.weights'", "'/forceset/tau' names no state"});
  expectRefused(swingUpProblem("final = 2", "[goals.a]\ntype = \"implicit-accelerations\"\n"),
                {"key 'goals.a'", "implicit mode only"});
  expectRefused(swingUpProblem("final = 2", "[goals.l]\ntype = \"multiplier-penalty\"\n"),
                {"key 'goals.l'", "no kinematic constraint"});
}

TEST(SolveProblemFile, BadParametersAreNamed) {
  const std::string implicitMode = "\n[dynamics]\nmode = \"implicit\"\n";
  expectRefused(swingUpProblem() + implicitMode +
                    "\n[parameters]\n\"/bodyset/bob/length\" = { bounds = [0, 1] }\n",
                {"key 'parameters.\"/bodyset/bob/length\"'", "expected a body mass"});
  expectRefused(swingUpProblem() + implicitMode +
                    "\n[parameters]\n\"/bodyset/rod/mass\" = { bounds = [0, 1] }\n",
                {"key 'parameters.\"/bodyset/rod/mass\"'", "no body 'rod'"});
  expectRefused(
      swingUpProblem() + implicitMode + "\n[parameters]\n\"/bodyset/bob/mass\" = { guess = 1 }\n",
      {"key 'parameters.\"/bodyset/bob/mass\".bounds'", "required"});
  expectRefused(swingUpProblem() + implicitMode +
                    "\n[parameters]\n\"/bodyset/bob/mass\" = { bounds = [0.5, 2], guess = 3 }\n",
                {"key 'parameters.\"/bodyset/bob/mass\".guess'", "within"});
  expectRefused(swingUpProblem() + implicitMode +
                    "\n[parameters]\n\"/bodyset/bob/mass\" = { bounds = [-1, 2] }\n",
                {"key 'parameters.\"/bodyset/bob/mass\"'", "must not be negative"});
}

TEST(SolveProblemFile, BadConstraintsAreNamed) {
  const std::string implicitMode = "\n[dynamics]\nmode = \"implicit\"\n";
  const std::string line =
      "\n[constraints.tip]\ntype = \"point-on-line\"\nbody = \"bob\"\nnormals = [0, 1, 0]\n";
  expectRefused(swingUpProblem() + line, {"key 'constraints.tip'", "dynamics.mode = 'implicit'"});
  expectRefused(swingUpProblem() + implicitMode + replaced(line, "\"bob\"", "\"rod\""),
                {"key 'constraints.tip'", "no body 'rod'"});
  expectRefused(swingUpProblem() + implicitMode + replaced(line, "[0, 1, 0]", "[0, 2, 0]"),
                {"key 'constraints.tip.normals'", "unit length"});
  expectRefused(
      swingUpProblem() + implicitMode + replaced(line, "[0, 1, 0]", "[[0, 1, 0], [0, 1, 0]]"),
      {"key 'constraints.tip.normals'", "orthogonal"});
  expectRefused(swingUpProblem() + implicitMode + replaced(line, "[0, 1, 0]", "[0, 1]"),
                {"key 'constraints.tip.normals'", "3 finite numbers"});
  expectRefused(swingUpProblem() + implicitMode + replaced(line, "point-on-line", "point-on-plane"),
                {"key 'constraints.tip.type'", "point-on-line"});
}

TEST(SolveProblemFile, BadPathConstraintsAreNamed) {
  const std::string path =
      "\n[path-constraints.c]\ntype = \"linear\"\nterms = { \"/forceset/tau\" = 1 }\n"
      "bounds = [-0.5, 0.5]\n";
  expectRefused(swingUpProblem() + replaced(path, "/forceset/tau", "/forceset/tau2"),
                {"key 'path-constraints.c.terms'", "'/forceset/tau2' is no variable",
                 "/jointset/pin/theta/value"});
  expectRefused(swingUpProblem() + replaced(path, "bounds = [-0.5, 0.5]\n", ""),
                {"key 'path-constraints.c.bounds'", "required"});
  expectRefused(swingUpProblem() + replaced(path, "\"linear\"", "\"nonlinear\""),
                {"key 'path-constraints.c.type'", "expected 'linear'"});
  expectRefused(swingUpProblem() + replaced(path, "= 1 }", "= \"one\" }"),
                {"key 'path-constraints.c.terms.\"/forceset/tau\"'", "expected a number"});
}

}  // namespace
}  // namespace musco

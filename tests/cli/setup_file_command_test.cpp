// Setup files for every command (issue 15, item 2):
// - `--write-setup` writes every option the command's --help lists, and the file it writes
//   reads back as the same run: the outputs of `id`, `static-optimization`, `inverse` and
//   `compare` run from the written file equal, byte for byte, those of the command line;
// - an unknown key is refused (exit 2) naming the file, the line and the key, with the closest
//   key, before the required options are checked; an unknown option on the command line too.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>

#include "run_musco.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::slurp;
using test::sourcePath;
using test::TempDir;
namespace fs = std::filesystem;

std::set<std::string> optionsInHelp(const std::string& command) {
  const MuscoRun help = runMusco(command + " --help");
  EXPECT_EQ(help.exitCode, 0) << help.err;
  std::set<std::string> names;
  const std::regex option(R"(--([a-z0-9][a-z0-9-]*))");
  for (std::sregex_iterator it(help.out.begin(), help.out.end(), option), end; it != end; ++it)
    names.insert((*it)[1]);
  names.erase("help");
  names.erase("write-setup");
  return names;
}

std::set<std::string> keysInSetup(const std::string& text) {
  std::set<std::string> keys;
  const std::regex key(R"((^|\n)(# )?([a-z0-9][a-z0-9-]*) =)");
  for (std::sregex_iterator it(text.begin(), text.end(), key), end; it != end; ++it)
    keys.insert((*it)[3]);
  return keys;
}

TEST(SetupFileCommand, WriteSetupWritesEveryOptionOfEveryCommand) {
  TempDir dir;
  for (const std::string command : {"info", "id", "geometry", "fit-paths", "inverse",
                                    "static-optimization", "verify", "compare", "report"}) {
    const std::string file = dir.file(command + ".toml");
    const MuscoRun run = runMusco(command + " --write-setup " + file);
    ASSERT_EQ(run.exitCode, 0) << command << "\n" << run.out << run.err;
    const std::string text = slurp(file);
    EXPECT_EQ(keysInSetup(text), optionsInHelp(command)) << command << "\n" << text;
    // Every key has its one-line comment just above it.
    EXPECT_FALSE(
        std::regex_search(text, std::regex(R"(\n(# )?[a-z0-9-]+ =[^\n]*\n(# )?[a-z0-9-]+ =)")))
        << command << "\n"
        << text;
  }
  // Defaults are written as values; an option without one is commented out.
  const std::string inverse = slurp(dir.file("inverse.toml"));
  EXPECT_NE(inverse.find("\nmesh-interval = 0.02\n"), std::string::npos) << inverse;
  EXPECT_NE(inverse.find("\ntranscription = \"hermite-simpson\"\n"), std::string::npos);
  EXPECT_NE(inverse.find("\nquiet = false\n"), std::string::npos);
  EXPECT_NE(inverse.find("\n# t0 =\n"), std::string::npos);
  EXPECT_NE(inverse.find("OpenSim model (.osim) (required)\n# model =\n"), std::string::npos);
}

/// The text without its `solver_duration=` header line (the one line a rerun changes).
std::string withoutDuration(const std::string& text) {
  return std::regex_replace(text, std::regex("\nsolver_duration=[^\n]*"), "");
}

/// Runs `arguments` twice, from the command line and from the setup file it writes with
/// `--write-setup` (in another folder, so relative paths must be rewritten), and compares the
/// output files byte for byte.
void expectRoundTrip(const std::string& command, const std::string& arguments,
                     const std::vector<std::string>& outputs, const TempDir& dir) {
  fs::create_directories(dir.file("setup"));
  const std::string setup = dir.file("setup/" + command + ".toml");
  const MuscoRun write = runMusco(command + " " + arguments + " --write-setup " + setup);
  ASSERT_EQ(write.exitCode, 0) << write.out << write.err;
  for (const std::string& o : outputs) EXPECT_FALSE(fs::exists(dir.file(o))) << "ran the command";

  const MuscoRun flags = runMusco(command + " " + arguments);
  ASSERT_EQ(flags.exitCode, 0) << flags.out << flags.err;
  std::vector<std::string> fromFlags;
  for (const std::string& o : outputs) {
    fromFlags.push_back(slurp(dir.file(o)));
    fs::remove(dir.file(o));
  }
  const MuscoRun file = runMusco(command + " " + setup);
  ASSERT_EQ(file.exitCode, 0) << slurp(setup) << file.out << file.err;
  for (size_t i = 0; i < outputs.size(); ++i) {
    ASSERT_TRUE(fs::exists(dir.file(outputs[i]))) << outputs[i] << "\n" << slurp(setup);
    EXPECT_FALSE(fromFlags[i].empty());
    EXPECT_EQ(withoutDuration(slurp(dir.file(outputs[i]))), withoutDuration(fromFlags[i]))
        << command << ": " << outputs[i];
  }
}

TEST(SetupFileCommand, RunningFromTheWrittenFileGivesTheSameResults) {
  const std::string gait = sourcePath("data/gait10dof18musc/");
  const std::string model = sourcePath("models/gait10dof18musc/subject01.osim");
  {
    TempDir dir;
    expectRoundTrip("id",
                    "--model " + model + " --kinematics " + gait + "subject01_walk_IK.mot" +
                        " --external-loads " + gait + "subject01_walk_grf.xml" +
                        " --filter 6 --t0 0.6 --t1 1.2 --quiet --output " + dir.file("id.sto"),
                    {"id.sto"}, dir);
  }
  {
    TempDir dir;
    expectRoundTrip("static-optimization",
                    "--model " + model + " --kinematics " + gait + "subject01_walk_IK.mot" +
                        " --external-loads " + gait + "subject01_walk_grf.xml" +
                        " --filter 6 --t0 0.6 --t1 0.9 --reserves 10 --quiet --output-prefix " +
                        dir.file("so"),
                    {"so_activation.sto", "so_force.sto"}, dir);
  }
  {
    TempDir dir;
    expectRoundTrip("inverse",
                    sourcePath("examples/gait10dof18musc_inverse.toml") +
                        " --t0 0.62 --t1 0.9 --mesh-interval 0.04 --quiet" + " --output " +
                        dir.file("sol.sto"),
                    {"sol.sto"}, dir);
  }
  {
    TempDir dir;
    const std::string moco =
        sourcePath("data/rajagopal18/reference/std_testMocoInverse_subject_18musc_solution.sto");
    expectRoundTrip("compare",
                    moco + " " + moco + " --states '.*/activation' --rms-tolerance 1e-2 --report " +
                        dir.file("compare.json"),
                    {"compare.json"}, dir);
  }
}

TEST(SetupFileCommand, UnknownKeyIsNamedWithItsLineAndTheClosestKey) {
  TempDir dir;
  // No --model, no --kinematics: the key is named before the required options are missed.
  const std::string setup =
      dir.write("typo.toml", "# a comment\ntolerance = 1e-4\nmesh-intervl = 0.02\n");
  MuscoRun run = runMusco("inverse " + setup + " --output " + dir.file("sol.sto"));
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find(setup + ":3: unknown key 'mesh-intervl' for musco inverse (did you mean "
                                 "'mesh-interval'?)"),
            std::string::npos)
      << run.err;
  EXPECT_EQ(run.err.find("required"), std::string::npos) << run.err;

  const std::string underscore = dir.write("underscore.toml", "mesh_intervl = 0.02\n");
  run = runMusco("inverse " + underscore);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find(":1: unknown key 'mesh_intervl' for musco inverse (did you mean "
                         "'mesh-interval'?)"),
            std::string::npos)
      << run.err;

  const std::string far = dir.write("far.toml", "\n\ncolour = \"blue\"\n");
  run = runMusco("id " + far);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find(far + ":3: unknown key 'colour' for musco id (`musco id --write-setup "
                               "FILE.toml` writes every key)"),
            std::string::npos)
      << run.err;

  run = runMusco("inverse --mesh-intervl 0.02");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("musco inverse: unknown option '--mesh-intervl' (did you mean "
                         "'--mesh-interval'?)"),
            std::string::npos)
      << run.err;
  EXPECT_TRUE(dir.entries().size() == 3) << "nothing written";
}

}  // namespace
}  // namespace musco

// Runs every HostileCase instantiated in tests/cli/hostile_*_test.cpp (hostile_case.hpp).
#include "hostile_case.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "hostile_inputs.hpp"
#include "run_musco.hpp"

namespace musco::test {
namespace {

std::string substitute(std::string text, const TempDir& dir) {
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"{dir}", dir.path().string()},
        std::pair<std::string, std::string>{"{src}", MUSCO_SOURCE_DIR}}) {
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at))
      text.replace(at, key.size(), value);
  }
  return text;
}

/// True if `message` contains `file:N:` with N a positive line number.
bool namesLine(const std::string& message, const std::string& file) {
  for (size_t at = message.find(file + ":"); at != std::string::npos;
       at = message.find(file + ":", at + 1)) {
    size_t i = at + file.size() + 1, digits = 0;
    while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i])))
      ++i, ++digits;
    if (digits > 0 && i < message.size() && message[i] == ':' &&
        message[at + file.size() + 1] != '0')
      return true;
  }
  return false;
}

TEST_P(Hostile, ExitsTwoNamingTheFileAndWritesNothing) {
  const HostileCase& c = GetParam();
  TempDir dir;
  std::set<std::string> inputs;
  for (const auto& [name, content] : c.files) {
    dir.write(name, content);
    inputs.insert(name);
  }
  const MuscoRun run = runMusco(substitute(c.arguments, dir));
  const std::string message = run.err.substr(0, 4000);
  EXPECT_EQ(run.exitCode, 2) << message;
  EXPECT_NE(run.err.find("error: "), std::string::npos) << message;
  EXPECT_EQ(run.err.find("internal error"), std::string::npos) << message;
  const std::string file = substitute(c.file, dir);
  if (!file.empty())
    EXPECT_NE(run.err.find(file), std::string::npos) << message << "\n  expected the file " << file;
  if (c.line) EXPECT_TRUE(namesLine(run.err, file)) << message << "\n  expected " << file << ":N:";
  for (const std::string& text : c.mentions)
    EXPECT_NE(run.err.find(substitute(text, dir)), std::string::npos)
        << message << "\n  expected " << text;
  std::vector<std::string> entries = dir.entries();
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, std::vector<std::string>(inputs.begin(), inputs.end()))
      << "musco wrote a file";
  EXPECT_LT(run.err.size(), 20000u) << "the message is " << run.err.size() << " bytes long";
}

TEST(HostileBase, TheUnbrokenInputsSucceed) {
  TempDir dir;
  dir.write("model.osim", kHostileModel);
  dir.write("q.sto", hostileKinematics());
  dir.write("grf.mot", hostileGrfTable());
  dir.write("loads.xml", hostileLoadsXml());
  const std::string inputs = " --model {dir}/model.osim --kinematics {dir}/q.sto";
  for (const std::string& arguments : std::vector<std::string>{
           "info {dir}/model.osim", "info {dir}/q.sto", "info {dir}/loads.xml",
           "id" + inputs + " --external-loads {dir}/loads.xml --output {dir}/id.sto",
           "geometry" + inputs + " --output {dir}/l.sto",
           "static-optimization" + inputs +
               " --external-loads {dir}/loads.xml --reserves 100 --output-prefix {dir}/so",
           "inverse" + inputs + kHostileInverseOptions + " --output {dir}/sol.sto"}) {
    const MuscoRun run = runMusco(substitute(arguments, dir));
    EXPECT_EQ(run.exitCode, 0) << arguments << "\n" << run.err;
  }
}

}  // namespace
}  // namespace musco::test

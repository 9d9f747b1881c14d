// Hostile ExternalLoads, ForceSet and setup files, and hostile command-line values, through
// `musco id`, `static-optimization`, `inverse` and `verify` on the tiny model
// (hostile_case.hpp).
#include <string>

#include "hostile_case.hpp"
#include "hostile_inputs.hpp"
#include "run_musco.hpp"

namespace musco::test {
namespace {

const std::string kInputs = " --model {dir}/model.osim --kinematics {dir}/q.sto";
const std::string kIdLoads =
    "id" + kInputs + " --external-loads {dir}/loads.xml --output {dir}/out.sto";
// Without --mesh-interval, which some cases give.
const std::string kInverse =
    "inverse" + kInputs + " --reserves 100 --tendon rigid --quiet --output {dir}/out.sto";
const std::string kSo =
    "static-optimization" + kInputs + " --reserves 100 --output-prefix {dir}/so";

/// The unbroken files with `name` replaced by `content` (or added).
std::vector<std::pair<std::string, std::string>> inputsWith(const std::string& name,
                                                            const std::string& content) {
  std::vector<std::pair<std::string, std::string>> files = {{"model.osim", kHostileModel},
                                                            {"q.sto", hostileKinematics()},
                                                            {"grf.mot", hostileGrfTable()},
                                                            {"loads.xml", hostileLoadsXml()}};
  for (auto& file : files)
    if (file.first == name) return file.second = content, files;
  files.emplace_back(name, content);
  return files;
}

HostileCase loadsCase(std::string name, std::string file, std::string content, bool line,
                      std::vector<std::string> mentions) {
  return {std::move(name),    inputsWith(file, std::move(content)), kIdLoads, "{dir}/" + file, line,
          std::move(mentions)};
}

HostileCase optionCase(std::string name, std::string command, std::vector<std::string> mentions) {
  return {
      std::move(name),    inputsWith("q.sto", hostileKinematics()), std::move(command), "", false,
      std::move(mentions)};
}

const char* const kForceSet = R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
  <ForceSet name="extra">
    <objects>
      <CoordinateActuator name="extra_q2">
        <coordinate>COORD</coordinate>
        <optimal_force>OPTIMAL</optimal_force>
      </CoordinateActuator>
    </objects>
  </ForceSet>
</OpenSimDocument>
)";

std::string forceSet(const std::string& coordinate, const std::string& optimalForce) {
  return replaced(replaced(kForceSet, "COORD", coordinate), "OPTIMAL", optimalForce);
}

HostileCase setupCase(std::string name, std::string toml, bool line,
                      std::vector<std::string> mentions) {
  return {std::move(name),
          inputsWith("setup.toml", std::move(toml)),
          "inverse {dir}/setup.toml --output {dir}/out.sto",
          "{dir}/setup.toml",
          line,
          std::move(mentions)};
}

std::vector<HostileCase> commandCases() {
  const std::string grf = hostileGrfTable();
  const std::string loads = hostileLoadsXml();
  const std::string setup = "model = \"model.osim\"\nkinematics = \"q.sto\"\nreserves = 100\n";
  return {
      loadsCase("LoadsOnMissingBody", "loads.xml", hostileLoadsXml("zz"), true,
                {"ExternalForce 'plate'", "'zz'"}),
      loadsCase("LoadsMissingDataFile", "loads.xml", hostileLoadsXml("b", "nope.mot"), true,
                {"<datafile>", "nope.mot"}),
      loadsCase("LoadsDataFileIsTheXml", "loads.xml", hostileLoadsXml("b", "loads.xml"), false,
                {"endheader"}),
      loadsCase("LoadsEmpty", "loads.xml", "", true, {"malformed XML"}),
      loadsCase("LoadsCut", "loads.xml", loads.substr(0, loads.find("<point_identifier>")), true,
                {"malformed XML"}),
      loadsCase("LoadsIdentifierMatchesNothing", "loads.xml",
                replaced(loads, "<force_identifier>f_v", "<force_identifier>zz"), true,
                {"'zz' matches 0 columns"}),
      loadsCase("LoadsNoForceOrTorque", "loads.xml",
                replaced(loads, "<force_identifier>f_v</force_identifier>", ""), true,
                {"ExternalForce 'plate'", "force_identifier"}),
      loadsCase("LoadsDuplicateForce", "loads.xml",
                replaced(loads, "</objects>",
                         loads.substr(loads.find("<ExternalForce"),
                                      loads.find("</objects>") - loads.find("<ExternalForce")) +
                             "</objects>"),
                true, {"a second ExternalForce named 'plate'"}),
      loadsCase("GrfNaN", "grf.mot", replaced(grf, "0.05\t1\t10.000", "0.05\t1\tnan"), false,
                {"column 'f_vy'", "time 0.05"}),
      loadsCase("GrfHuge", "grf.mot", replaced(grf, "0.05\t1\t10.000", "0.05\t1\t1e290"), false,
                {"column 'f_vy'", "time 0.05", "1e+290", "at most 1e+06"}),
      loadsCase("GrfCut", "grf.mot", grf.substr(0, grf.find("0.10\t1")) + "0.10\t1\t1", true,
                {"expected 7 values"}),
      {"ActuatorsOnMissingCoordinate",
       inputsWith("extra.xml", forceSet("zz", "10")),
       kSo + " --actuators {dir}/extra.xml",
       "{dir}/extra.xml",
       true,
       {"'zz'"}},
      {"ActuatorsNaNOptimalForce",
       inputsWith("extra.xml", forceSet("q2", "nan")),
       kSo + " --actuators {dir}/extra.xml",
       "{dir}/extra.xml",
       true,
       {"<optimal_force>"}},
      {"ActuatorsNotAForceSet",
       inputsWith("extra.xml", hostileLoadsXml()),
       kSo + " --actuators {dir}/extra.xml",
       "{dir}/extra.xml",
       true,
       {"<ForceSet>"}},
      {"ActuatorsIsAFolder",
       inputsWith("q.sto", hostileKinematics()),
       kSo + " --actuators {dir}",
       "{dir}",
       false,
       {"folder"}},
      {"ModelIsADevice",
       inputsWith("q.sto", hostileKinematics()),
       "id --model /dev/zero --kinematics {dir}/q.sto --output {dir}/out.sto",
       "/dev/zero",
       false,
       {"device"}},
      {"KinematicsIsADevice",
       inputsWith("q.sto", hostileKinematics()),
       "id --model {dir}/model.osim --kinematics /dev/zero --output {dir}/out.sto",
       "/dev/zero",
       false,
       {"device"}},
      {"ModelIsAFolder",
       inputsWith("q.sto", hostileKinematics()),
       "id --model {dir} --kinematics {dir}/q.sto --output {dir}/out.sto",
       "{dir}",
       false,
       {"folder"}},
      {"VerifyKinematicsAsSolution",
       inputsWith("q.sto", hostileKinematics()),
       "verify" + kInputs + kHostileInverseOptions +
           " --solution {dir}/q.sto --output {dir}/v.json",
       "{dir}/q.sto",
       false,
       {"grid"}},
      setupCase("SetupInvalidToml", setup + "tolerance = \n", true, {"invalid TOML"}),
      setupCase("SetupBinaryGarbage", std::string("\x00\xff\x01garbage", 10), true,
                {"invalid TOML"}),
      setupCase("SetupDeepArrays",
                setup + "weld = " + std::string(100000, '[') + std::string(100000, ']') + "\n",
                true, {"invalid TOML"}),
      setupCase("SetupTableValue", setup + "[section]\nkey = 1\n", false, {"'section'"}),
      setupCase("SetupUnknownKey", setup + "bogus = 1\n", true, {"unknown key 'bogus'"}),
      optionCase("WindowShorterThanOneMeshInterval",
                 kInverse + " --t0 0.1 --t1 0.11 --mesh-interval 0.05",
                 {"--mesh-interval", "window"}),
      optionCase("WindowReversed", kInverse + " --t0 0.15 --t1 0.1", {"--t1 must exceed --t0"}),
      optionCase("WindowOutsideTheData", kInverse + " --t0 0.5 --t1 0.6", {"0.5"}),
      optionCase("MeshIntervalZero", kInverse + " --mesh-interval 0", {"--mesh-interval"}),
      optionCase("MeshIntervalTiny", kInverse + " --mesh-interval 1e-300", {"--mesh-interval"}),
      optionCase("MeshIntervalNaN", kInverse + " --mesh-interval nan", {"--mesh-interval"}),
      optionCase("StartTimeNaN", kInverse + " --t0 nan", {"--t0"}),
      optionCase("FilterNaN", kInverse + " --filter nan", {"--filter"}),
      optionCase("ReservesNaN", kInverse + " --reserves nan", {"--reserves"}),
      optionCase("StepIntervalZero", kSo + " --step-interval 0", {"--step-interval"}),
      optionCase("IpoptOptionUnknown", kInverse + " --ipopt-option mu_int=0.1",
                 {"--ipopt-option mu_int=0.1", "no option of that name"}),
      optionCase("IpoptOptionNotANumber", kInverse + " --ipopt-option mu_init=fast",
                 {"--ipopt-option mu_init=fast", "expected a number"}),
      optionCase("IpoptOptionInfinite", kInverse + " --ipopt-option tol=1e999",
                 {"--ipopt-option tol=1e999", "expected a finite number"}),
      optionCase("IpoptOptionNaN", kInverse + " --ipopt-option tol=nan",
                 {"--ipopt-option tol=nan", "expected a finite number"}),
      optionCase("IpoptOptionNotAnInteger", kInverse + " --ipopt-option max_iter=2.5",
                 {"--ipopt-option max_iter=2.5", "expected an integer"}),
      optionCase("IpoptOptionOutOfRange", kInverse + " --ipopt-option mu_init=-1",
                 {"--ipopt-option mu_init=-1", "refused"}),
      optionCase("IpoptOptionBadChoice", kInverse + " --ipopt-option mu_strategy=fastest",
                 {"--ipopt-option mu_strategy=fastest", "refused"}),
      optionCase("IpoptOptionWithoutValue", kInverse + " --ipopt-option mu_init",
                 {"--ipopt-option 'mu_init'", "NAME=VALUE"}),
      optionCase("IpoptOptionOtherLinearSolver", kInverse + " --ipopt-option linear_solver=ma27",
                 {"only the mumps linear solver"}),
      optionCase("IdStartTimeAfterEnd",
                 "id" + kInputs + " --t0 0.15 --t1 0.1 --output {dir}/out.sto",
                 {"time window [0.15, 0.1] s is reversed"}),
  };
}

INSTANTIATE_TEST_SUITE_P(Commands, Hostile, testing::ValuesIn(commandCases()), hostileName);

// A solution of another problem (another window) given to `musco verify` is refused, naming the
// solution file.
TEST(HostileCommands, VerifyRefusesASolutionOfAnotherProblem) {
  TempDir dir;
  for (const auto& [name, content] : inputsWith("q.sto", hostileKinematics()))
    dir.write(name, content);
  const std::string inputs = " --model " + dir.file("model.osim") + " --kinematics " +
                             dir.file("q.sto") + kHostileInverseOptions;
  const MuscoRun solve = runMusco("inverse" + inputs + " --output " + dir.file("sol.sto"));
  ASSERT_EQ(solve.exitCode, 0) << solve.err;
  const MuscoRun verify = runMusco("verify" + inputs + " --t1 0.1 --solution " +
                                   dir.file("sol.sto") + " --output " + dir.file("v.json"));
  EXPECT_EQ(verify.exitCode, 2) << verify.err;
  EXPECT_NE(verify.err.find(dir.file("sol.sto")), std::string::npos) << verify.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("v.json")));
}

}  // namespace
}  // namespace musco::test

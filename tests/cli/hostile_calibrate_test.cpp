// Hostile calibration manifests through `musco calibrate` on the bundled gait10dof18musc data
// (hostile_case.hpp): each ends with exit 2, names the manifest (with the line where the
// manifest has one), and writes nothing.
#include <fstream>
#include <sstream>
#include <string>

#include "hostile_case.hpp"
#include "run_musco.hpp"

namespace musco::test {
namespace {

const std::string kSource = MUSCO_SOURCE_DIR;

std::string common(const std::string& tendon = "implicit") {
  return "model = \"" + kSource + "/models/gait10dof18musc/subject01.osim\"\n" + "kinematics = \"" +
         kSource + "/data/gait10dof18musc/subject01_walk_IK.mot\"\n" + "external-loads = \"" +
         kSource + "/data/gait10dof18musc/subject01_walk_grf.xml\"\n" + "tendon = \"" + tendon +
         "\"\nreserves = 10\nmesh-interval = 0.05\n";
}

const std::string kCalibrate = "[calibrate]\nmuscles = [\"soleus_r\"]\n";
const std::string kTrials =
    "[[trial]]\nname = \"a\"\nt0 = 0.62\nt1 = 1.0\n[[trial]]\nname = \"b\"\nt0 = 1.0\nt1 = 1.4\n";

HostileCase manifestCase(std::string name, std::string manifest, bool line,
                         std::vector<std::string> mentions,
                         const std::string& extraArguments = "") {
  return {std::move(name),
          {{"calibrate.toml", std::move(manifest)}},
          "calibrate {dir}/calibrate.toml --output-model {dir}/out.osim --quiet" + extraArguments,
          "{dir}/calibrate.toml",
          line,
          std::move(mentions)};
}

std::string readSource(const std::string& path) {
  std::ifstream in(kSource + "/" + path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<HostileCase> calibrateCases() {
  std::vector<HostileCase> cases = {
      manifestCase("CalibrateInvalidToml", common() + "tolerance = \n" + kCalibrate + kTrials, true,
                   {"invalid TOML"}),
      manifestCase("CalibrateNoCalibrateTable", common() + kTrials, false, {"[calibrate]"}),
      manifestCase("CalibrateNoTrials", common() + kCalibrate, false, {"[[trial]]"}),
      manifestCase("CalibrateUnknownMuscle",
                   common() + "[calibrate]\nmuscles = [\"solues_r\"]\n" + kTrials, false,
                   {"'solues_r' is not a muscle"}),
      manifestCase("CalibrateMuscleTwice",
                   common() + "[calibrate]\nmuscles = [\"soleus_r\", \"soleus_r\"]\n" + kTrials,
                   true, {"listed twice"}),
      manifestCase("CalibrateUnknownParameter",
                   common() + kCalibrate + "parameters = [\"optimal_fibre_length\"]\n" + kTrials,
                   true, {"'optimal_fibre_length'"}),
      manifestCase("CalibrateBoundsExcludeNominal",
                   common() + kCalibrate + "optimal-fiber-length-bounds = [1.2, 1.3]\n" + kTrials,
                   true, {"lower ≤ 1 ≤ upper"}),
      manifestCase("CalibrateUnknownCalibrateKey",
                   common() + kCalibrate + "regularisation = 1\n" + kTrials, true,
                   {"regularisation"}),
      manifestCase("CalibrateTrialWithoutWindow",
                   common() + kCalibrate + "[[trial]]\nname = \"a\"\nt0 = 0.62\n", true,
                   {"trial 'a'", "expected t0 and t1"}),
      manifestCase("CalibrateTrialWithoutName",
                   common() + kCalibrate + "[[trial]]\nt0 = 0.62\nt1 = 1.0\n", true,
                   {"needs a name"}),
      manifestCase("CalibrateDuplicateTrialNames",
                   common() + kCalibrate +
                       "[[trial]]\nname = \"a\"\nt0 = 0.62\nt1 = 1.0\n[[trial]]\nname = \"a\"\n"
                       "t0 = 1.0\nt1 = 1.4\n",
                   true, {"two trials are named 'a'"}),
      manifestCase("CalibrateTrialUnknownOption",
                   common() + kCalibrate +
                       "[[trial]]\nname = \"a\"\nt0 = 0.62\nt1 = 1.0\nmesh-intervl = 0.02\n",
                   true, {"unknown key 'mesh-intervl'", "mesh-interval"}),
      manifestCase("CalibrateTrialBadOptionValue",
                   common() + kCalibrate +
                       "[[trial]]\nname = \"a\"\nt0 = 0.62\nt1 = 1.0\ntendon = \"springy\"\n",
                   true, {"trial 'a'", "--tendon"}),
      manifestCase("CalibrateRigidTendon", common("rigid") + kCalibrate + kTrials, false,
                   {"soleus_r", "rigid tendon"}),
      manifestCase("CalibrateTwoModels",
                   common() + kCalibrate + kTrials + "model = \"" + kSource +
                       "/models/gait10dof18musc/gait10dof18musc.osim\"\n",
                   false, {"a calibration is of one model"}),
  };
  // Fiber-length targets: a column that is no muscle, a window the samples do not cover.
  const std::string lengths =
      "lengths\nversion=1\nnRows=2\nnColumns=2\ninDegrees=no\nendheader\ntime\tCOLUMN\n"
      "0.5\t0.1\nEND\t0.1\n";
  auto lengthsCase = [&](std::string name, const std::string& column, const std::string& end,
                         std::vector<std::string> mentions) {
    std::string table = lengths;
    table.replace(table.find("COLUMN"), 6, column);
    table.replace(table.find("END"), 3, end);
    HostileCase c = manifestCase(
        std::move(name),
        common() + kCalibrate +
            "[[trial]]\nname = \"a\"\nt0 = 0.62\nt1 = 1.0\nfiber-lengths = \"lengths.sto\"\n",
        false, std::move(mentions));
    c.files.emplace_back("lengths.sto", table);
    c.file = "{dir}/lengths.sto";
    return c;
  };
  cases.push_back(lengthsCase("CalibrateFiberLengthsUnknownColumn", "solues_r", "1.5",
                              {"column 'solues_r'", "names no muscle"}));
  cases.push_back(
      lengthsCase("CalibrateFiberLengthsShortWindow", "soleus_r", "0.9", {"cover [0.5, 0.9] s"}));
  // The calibrated model may not replace its input.
  HostileCase same =
      manifestCase("CalibrateOutputIsTheInputModel",
                   "model = \"model.osim\"\nkinematics = \"" + kSource +
                       "/data/gait10dof18musc/subject01_walk_IK.mot\"\ntendon = \"implicit\"\n" +
                       kCalibrate + kTrials,
                   false, {"is the input model"});
  same.arguments = "calibrate {dir}/calibrate.toml --output-model {dir}/model.osim --quiet";
  same.files.emplace_back("model.osim", readSource("models/gait10dof18musc/subject01.osim"));
  same.file = "{dir}/model.osim";
  cases.push_back(same);
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Calibrate, Hostile, testing::ValuesIn(calibrateCases()), hostileName);

}  // namespace
}  // namespace musco::test

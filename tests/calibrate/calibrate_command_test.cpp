// `musco calibrate` end to end on the bundled example manifest: the calibrated model loads in
// `musco info`, differs from its input only on the estimated properties' lines, the estimates
// table has one row per parameter, each trial's solution carries its own objective terms, and
// the command warns that without EMG the estimates only lower the effort.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../cli/run_musco.hpp"
#include "io/table_reader.hpp"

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
  const test::MuscoRun run = test::runMusco(
      "calibrate " + source + "/examples/gait10dof18musc_calibrate.toml" + " --output-model " +
      dir.file("calibrated.osim") + " --solutions " + dir.path().string() + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.err.find("no trial has EMG"), std::string::npos) << run.err;
  // What the model file says is warned once, not once per trial (the manifest has two).
  for (const char* what : {"not modelled: 39 Marker", "not modelled: display geometry"}) {
    const std::size_t first = run.err.find(what);
    EXPECT_NE(first, std::string::npos) << what << "\n" << run.err;
    EXPECT_EQ(run.err.find(what, first + 1), std::string::npos) << what << "\n" << run.err;
  }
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
  // Each trial's header: its own terms under musco inverse's names, summing to its objective;
  // the trials' objectives and the regularisation sum to the calibration's.
  double trials = 0, calibration = 0;
  for (const char* trial : {"first_half", "second_half"}) {
    const Table t = readTable(dir.file(std::string(trial) + ".sto"));
    EXPECT_EQ(t.metadataValue("calibration_trial").value_or(""), trial);
    double terms = 0;
    int count = 0;
    for (const auto& [key, value] : t.metadata)
      if (key.rfind("objective_", 0) == 0) {
        EXPECT_EQ(key.find(':'), std::string::npos) << key;
        terms += std::stod(value);
        ++count;
      }
    EXPECT_EQ(count, 3) << trial;  // excitation, actuator effort, implicit derivatives
    EXPECT_TRUE(t.metadataValue("objective_excitation_effort")) << trial;
    const double objective = std::stod(t.metadataValue("objective").value_or("nan"));
    EXPECT_NEAR(terms, objective, 1e-12 * objective) << trial;
    trials += objective;
    calibration = std::stod(t.metadataValue("calibration_objective").value_or("nan"));
  }
  const std::size_t at = run.out.find("objective_parameter_regularization");
  ASSERT_NE(at, std::string::npos) << run.out;
  const double regularization =
      std::stod(run.out.substr(run.out.find_first_of("0123456789", at + 34)));
  EXPECT_GT(regularization, 0);
  EXPECT_NEAR(trials + regularization, calibration, 1e-9 * calibration);
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// The tendon stiffness goes into the model as the strain it implies, where the muscle type
// reads it: Millard's TendonForceLengthCurve holds only a comment in this model, so the
// strain is inserted there, εT0 = ln 6 / kT of the estimates table.
TEST(CalibrateCommand, WritesTheStiffnessAsTheTendonStrainItImplies) {
  test::TempDir dir;
  const std::string source = MUSCO_SOURCE_DIR;
  std::string manifest = test::slurp(source + "/examples/gait10dof18musc_calibrate.toml");
  const auto at = manifest.find("parameters = [");
  manifest.replace(at, manifest.find('\n', at) - at, "parameters = [\"tendon_stiffness\"]");
  for (const char* path : {"../models/", "../data/", "gait10dof18musc_reserves"}) {
    const std::string absolute = std::string(path).rfind("../", 0) == 0
                                     ? source + "/" + std::string(path).substr(3)
                                     : source + "/examples/" + path;
    for (auto i = manifest.find(path); i != std::string::npos;
         i = manifest.find(path, i + absolute.size()))
      manifest.replace(i, std::string(path).size(), absolute);
  }
  dir.write("stiffness.toml", manifest);
  const test::MuscoRun run = test::runMusco("calibrate " + dir.file("stiffness.toml") +
                                            " --output-model " + dir.file("k.osim") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::vector<std::string> table = linesOf(test::slurp(dir.file("k_estimates.tsv")));
  ASSERT_EQ(table.size(), 10u);  // 9 muscles
  const std::string model = test::slurp(dir.file("k.osim"));
  for (size_t r = 1; r < table.size(); ++r) {
    std::istringstream row(table[r]);
    std::string muscle, parameter;
    double nominal = 0, estimate = 0;
    std::getline(row, muscle, '\t');
    std::getline(row, parameter, '\t');
    row >> nominal >> estimate;
    EXPECT_EQ(parameter, "tendon_stiffness");
    EXPECT_NEAR(nominal, std::log(6.0) / 0.049, 1e-9) << muscle;  // the model's default strain
    // The muscle's inserted strain reads back as ln 6 / kT.
    const auto start = model.find("<Millard2012EquilibriumMuscle name=\"" + muscle + "\">");
    ASSERT_NE(start, std::string::npos) << muscle;
    const auto curve = model.find("<TendonForceLengthCurve", start);
    const auto value = model.find("<strain_at_one_norm_force>", curve);
    ASSERT_LT(value, model.find("</TendonForceLengthCurve>", curve)) << muscle;
    const double strain = std::stod(model.substr(value + 26));
    EXPECT_NEAR(strain, std::log(6.0) / estimate, 1e-12) << muscle;
  }
}

}  // namespace
}  // namespace musco

// `musco compare` (issue 15, item 6): Moco's RMS criterion from the command line.
// - musco's rajagopal18 preset against Moco's own solution gives the figures the fidelity test
//   (tests/inverse/moco_reference_test.cpp) computes with the library, and a tampered copy of
//   Moco's solution fails (exit 1) naming the tampered column;
// - two tables on different time grids with a known offset give the closed-form RMS and max;
// - `musco id` against OpenSim's own inverse dynamics (a plain table: one group of columns);
// - bad input (a missing column, a pattern matching nothing, no overlap, a bad regex, a missing
//   file) is exit 2 naming the file and column, and no report is written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "run_musco.hpp"
#include "signal/trajectory_rms.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::sourcePath;
using test::TempDir;
using Json = nlohmann::json;

const char* kMocoSolution =
    "data/rajagopal18/reference/std_testMocoInverse_subject_18musc_solution.sto";
const char* kMuscleStates = "'.*/(activation|normalized_tendon_force)'";

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

SampledTrajectory sample(const Table& t, const std::vector<std::string>& labels) {
  SampledTrajectory s{t.time, Eigen::MatrixXd(t.numRows(), labels.size()), t.sourceFile};
  for (size_t c = 0; c < labels.size(); ++c) s.values.col(c) = t.column(labels[c]);
  return s;
}

Json readJson(const std::string& path) { return Json::parse(test::slurp(path)); }

/// A plain table: column a = 0.2 + 0.1 t² + offset, column b = 1 − t, on n rows over [t0, t1].
std::string writePlainTable(const TempDir& dir, const std::string& name, int n, double t0,
                            double t1, double offset) {
  Table t;
  t.labels = {"a", "b"};
  t.data.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double time = t0 + (t1 - t0) * i / (n - 1);
    t.time.push_back(time);
    t.data(i, 0) = 0.2 + 0.1 * time * time + offset;  // quadratics are reproduced exactly
    t.data(i, 1) = 1.0 - time;
  }
  writeTable(dir.file(name), t);
  return dir.file(name);
}

TEST(CompareCommand, Rajagopal18PresetAgainstMocoGivesTheFidelityTestsFigures) {
  TempDir dir;
  const std::string solution = dir.file("sol.sto"), report = dir.file("compare.json");
  const MuscoRun solve = runMusco("inverse " + sourcePath("examples/rajagopal18_inverse.toml") +
                                  " --output " + solution + " --quiet");
  ASSERT_EQ(solve.exitCode, 0) << solve.out << solve.err;

  const MuscoRun run =
      runMusco("compare " + solution + " " + sourcePath(kMocoSolution) + " --states " +
               kMuscleStates + " --rms-tolerance 2e-3 --report " + report);
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("verdict:   pass"), std::string::npos) << run.out;

  // The fidelity test's own selection and computation, through the library.
  const Table ours = readTable(solution), moco = readTable(sourcePath(kMocoSolution));
  std::vector<std::string> states, controls;
  for (const std::string& label : moco.labels) {
    if (endsWith(label, "/activation") || endsWith(label, "/normalized_tendon_force"))
      states.push_back(label);
    else if (label.rfind("/forceset/", 0) == 0 && label.find('/', 10) == std::string::npos)
      controls.push_back(label);
  }
  const double stateRms = calcMocoTrajectoryRms(sample(ours, states), sample(moco, states));
  const double controlRms = calcMocoTrajectoryRms(sample(ours, controls), sample(moco, controls));
  const Json j = readJson(report);
  EXPECT_EQ(j["groups"]["states"]["columns"], states.size());
  EXPECT_EQ(j["groups"]["controls"]["columns"], controls.size());
  EXPECT_NEAR(j["groups"]["states"]["rms"].get<double>(), stateRms, 1e-15);
  EXPECT_NEAR(j["groups"]["controls"]["rms"].get<double>(), controlRms, 1e-15);
  // The fidelity test's pins: the README's 2.7e-4 and 7.6e-4 (measured 2.74e-4, 7.57e-4),
  // within 3 %.
  EXPECT_NEAR(stateRms, 2.74e-4, 0.03 * 2.74e-4);
  EXPECT_NEAR(controlRms, 7.57e-4, 0.03 * 7.57e-4);
  EXPECT_TRUE(j["pass"].get<bool>());

  // A tampered copy of Moco's solution: soleus_r's activation raised by 0.05 over the cycle.
  Table tampered = moco;
  tampered.data.col(tampered.columnIndex("/forceset/soleus_r/activation")).array() += 0.05;
  const std::string copy = dir.file("tampered.sto");
  writeTable(copy, tampered);
  const std::string tamperedReport = dir.file("tampered.json");
  const MuscoRun bad =
      runMusco("compare " + solution + " " + copy + " --states " + kMuscleStates +
               " --rms-tolerance 2e-3 --max-tolerance 0.02 " + "--report " + tamperedReport);
  EXPECT_EQ(bad.exitCode, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("states: RMS"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("worst column /forceset/soleus_r/activation"), std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("/forceset/soleus_r/activation: max |difference|"), std::string::npos)
      << bad.out;
  const Json t = readJson(tamperedReport);
  EXPECT_FALSE(t["pass"].get<bool>());
  // 0.05 on one of 28 columns over the whole cycle: about 0.05/√28 on top of the agreement.
  EXPECT_NEAR(t["groups"]["states"]["rms"].get<double>(), 0.05 / std::sqrt(28.0), 1e-3);
  EXPECT_NEAR(t["columns"]["/forceset/soleus_r/activation"]["max"].get<double>(), 0.05, 0.01);
  EXPECT_NEAR(t["groups"]["controls"]["rms"].get<double>(), controlRms, 1e-15);  // untouched
}

TEST(CompareCommand, DifferentTimeGridsGiveTheClosedFormFigures) {
  TempDir dir;
  const std::string a = writePlainTable(dir, "a.sto", 45, 0.45, 1.0, 0.0);
  const std::string b = writePlainTable(dir, "b.sto", 31, 0.45, 1.0, 0.01);  // other times
  const std::string report = dir.file("r.json");
  MuscoRun run = runMusco("compare " + a + " " + b + " --rms-tolerance 0.0071 --report " + report);
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  Json j = readJson(report);
  EXPECT_NEAR(j["groups"]["columns"]["rms"].get<double>(), 0.01 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(j["columns"]["a"]["rms"].get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(j["columns"]["a"]["max"].get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(j["columns"]["b"]["max"].get<double>(), 0.0, 1e-12);
  EXPECT_EQ(j["groups"]["columns"]["worst_column"], "a");

  run = runMusco("compare " + a + " " + b + " --rms-tolerance 0.007");  // 0.00707 > 0.007
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("columns: RMS 7.071e-03 > 0.007"), std::string::npos) << run.out;
  run = runMusco("compare " + a + " " + b + " --max-tolerance 0.009");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("a: max |difference| 1.000e-02"), std::string::npos) << run.out;
  run = runMusco("compare " + a + " " + b + " --columns b --max-tolerance 1e-12");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  run = runMusco("compare " + a + " " + b);  // no tolerance: reported, not judged
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("not judged"), std::string::npos) << run.out;
}

TEST(CompareCommand, InverseDynamicsAgainstOpenSimsOwn) {
  TempDir dir;
  const std::string id = dir.file("id.sto");
  const MuscoRun solve = runMusco(
      "id --model " + sourcePath("data/gait10dof18musc/reference/subject01_pipeline.osim") +
      " --kinematics " + sourcePath("data/gait10dof18musc/subject01_walk_IK.mot") +
      " --external-loads " + sourcePath("data/gait10dof18musc/subject01_walk_grf.xml") +
      " --filter 6 --output " + id + " --quiet");
  ASSERT_EQ(solve.exitCode, 0) << solve.out << solve.err;
  const std::string reference = sourcePath("data/gait10dof18musc/reference/subject01_walk_ID.sto");
  const std::string report = dir.file("r.json");
  const MuscoRun run = runMusco("compare " + id + " " + reference + " --report " + report);
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  const Json j = readJson(report);
  const Table ref = readTable(reference);
  EXPECT_EQ(j["groups"]["columns"]["columns"], ref.labels.size());
  // The README's figure for `id`: the worst column is pelvis_tilt, 6.7e-5 N·m RMS (an offset).
  // OpenSim prints its times to 8 decimals, so the two first times differ by 1.25e-14 s: Moco's
  // rule would charge a whole sample of every column there (RMS 5.6 N·m), the slack does not.
  const double rms = j["groups"]["columns"]["rms"].get<double>();
  const double pelvisTilt = j["columns"]["pelvis_tilt_moment"]["rms"].get<double>();
  std::printf("id vs OpenSim: RMS %.3g over %zu columns, worst column %s (%.3g)\n", rms,
              ref.labels.size(), j["groups"]["columns"]["worst_column"].get<std::string>().c_str(),
              pelvisTilt);
  EXPECT_EQ(j["groups"]["columns"]["worst_column"], "pelvis_tilt_moment");
  EXPECT_NEAR(pelvisTilt, 6.7e-5, 0.5e-5);
  EXPECT_LT(rms, pelvisTilt);
  const MuscoRun strict = runMusco("compare " + id + " " + reference + " --rms-tolerance 2e-5");
  EXPECT_EQ(strict.exitCode, 1) << strict.out;
  EXPECT_NE(strict.out.find(" > 2e-05 (--rms-tolerance; worst column pelvis_tilt_moment)"),
            std::string::npos)
      << strict.out;
}

TEST(CompareCommand, BadInputNamesTheFileAndColumnAndWritesNothing) {
  TempDir dir;
  const std::string a = writePlainTable(dir, "a.sto", 11, 0.0, 1.0, 0.0);
  Table other = readTable(a);
  other.labels[1] = "c";
  const std::string c = dir.file("c.sto");
  writeTable(c, other);
  const std::string late = writePlainTable(dir, "late.sto", 11, 2.0, 3.0, 0.0);
  const std::string report = dir.file("r.json");
  struct Case {
    std::string arguments, message;
  };
  const std::string moco = sourcePath(kMocoSolution);
  const Case cases[] = {
      {a + " " + c, a + ": column 'c': missing; the reference " + c + " has it"},
      {a + " " + late, "its time range does not overlap"},
      {a + " " + c + " --columns 'x.*'", "--columns 'x.*': matches none of the reference's 2"},
      {a + " " + c + " --columns '('", "--columns '(': not a regular expression"},
      {a + " " + c + " --states '.*'", "no num_states/num_controls header"},
      {moco + " " + moco + " --states '.*/value' --columns a", "--columns excludes --states"},
      {a + " " + c + " --rms-tolerance -1", "--rms-tolerance -1: expected a finite number"},
      {a + " " + dir.file("none.sto"), "none.sto"},
  };
  for (const Case& k : cases) {
    const MuscoRun run = runMusco("compare " + k.arguments + " --report " + report);
    EXPECT_EQ(run.exitCode, 2) << k.arguments << "\n" << run.out << run.err;
    EXPECT_NE(run.err.find(k.message), std::string::npos) << k.arguments << "\n" << run.err;
    EXPECT_FALSE(std::filesystem::exists(report)) << k.arguments;
  }
}

TEST(CompareCommand, MocoSolutionAgainstItselfIsZeroForEveryGroup) {
  const std::string moco = sourcePath(kMocoSolution);
  TempDir dir;
  const std::string report = dir.file("r.json");
  const MuscoRun run = runMusco("compare " + moco + " " + moco +
                                " --rms-tolerance 0 --max-tolerance 0 --report " + report);
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const Json j = readJson(report);
  EXPECT_EQ(j["groups"]["states"]["columns"], 70);  // the header's num_states
  EXPECT_EQ(j["groups"]["controls"]["columns"], 33);
  EXPECT_EQ(j["solution_columns_not_compared"], 12);  // 2 multipliers, 10 derivatives
}

}  // namespace
}  // namespace musco

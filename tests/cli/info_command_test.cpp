// `musco info`: run the built executable on every sample table and ExternalLoads file and on
// bad input; check exit codes (0 ok, 2 bad input) and the printed row counts, which are
// counted independently from the files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "run_musco.hpp"

namespace musco {
namespace {

using test::TempDir;

using test::MuscoRun;
using test::runMusco;

// The integer after "key:" at the start of a line of `text`, or -1.
long fieldValue(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  return -1;
}

std::string fieldText(const std::string& text, const std::string& key) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind(key + ":", 0) == 0) {
      const size_t b = line.find_first_not_of(' ', key.size() + 1);
      return line.substr(b);
    }
  return "";
}

TEST(InfoCommand, EverySampleTablePrintsItsRowCount) {
  const std::vector<std::string> files = test::sampleTables();
  EXPECT_GE(files.size(), 15u);
  for (const std::string& path : files) {
    SCOPED_TRACE(path);
    const MuscoRun run = runMusco("info \"" + path + "\"");
    const test::RawTableFacts raw = test::rawTableFacts(path);
    std::cout << path << ": musco info says rows " << fieldValue(run.out, "rows")
              << ", the file has " << raw.rows << "\n";
    EXPECT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(fieldValue(run.out, "rows"), raw.rows) << run.out;
    EXPECT_EQ(fieldValue(run.out, "columns"), raw.labels - 1) << run.out;
    EXPECT_NE(fieldText(run.out, "sampling"), "");
    EXPECT_NE(fieldText(run.out, "units").rfind("inDegrees=", 0), std::string::npos);
  }
}

TEST(InfoCommand, SamplingAndUnits) {
  const MuscoRun ik =
      runMusco("info \"" + test::sourcePath("data/gait10dof18musc/subject01_walk_IK.mot") + "\"");
  EXPECT_EQ(ik.exitCode, 0);
  EXPECT_EQ(fieldText(ik.out, "header"), "Storage v1");
  EXPECT_EQ(fieldText(ik.out, "sampling"), "uniform, step 0.0166667 s (60 Hz)");
  EXPECT_EQ(fieldText(ik.out, "time"), "0 to 2.5 s");
  EXPECT_EQ(fieldText(ik.out, "units").rfind("inDegrees=yes", 0), 0u);
  EXPECT_NE(ik.out.find("     1  pelvis_tilt\n"), std::string::npos) << ik.out;

  const MuscoRun grf =
      runMusco("info \"" +
               test::sourcePath(
                   "data/gait10dof18musc/reference/static_optimization/subject01_walk1_grf.mot") +
               "\"");
  EXPECT_EQ(grf.exitCode, 0);
  EXPECT_EQ(fieldText(grf.out, "header"), "legacy SIMM .mot (no version line)");
  EXPECT_EQ(fieldText(grf.out, "sampling").rfind("non-uniform, steps ", 0), 0u) << grf.out;
}

TEST(InfoCommand, EverySampleExternalLoads) {
  for (const char* xml : {"data/gait10dof18musc/subject01_walk_grf.xml",
                          "data/gait10dof18musc/reference/static_optimization/externalForces.xml",
                          "data/rajagopal18/subject_walk_armless_external_loads.xml",
                          "data/rajagopal80/grf_walk.xml"}) {
    SCOPED_TRACE(xml);
    const MuscoRun run = runMusco("info \"" + test::sourcePath(xml) + "\"");
    EXPECT_EQ(run.exitCode, 0) << run.err;
    const std::string dataFile = fieldText(run.out, "data file");
    const test::RawTableFacts raw = test::rawTableFacts(dataFile);
    std::cout << xml << ": rows " << fieldValue(run.out, "rows") << " (file " << raw.rows << ")\n";
    EXPECT_GT(raw.rows, 0);
    EXPECT_EQ(fieldValue(run.out, "rows"), raw.rows);
    EXPECT_EQ(fieldValue(run.out, "forces"), 2);
    EXPECT_NE(run.out.find("    applied to body:    calcn_r\n"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("    applied to body:    calcn_l\n"), std::string::npos) << run.out;
  }
  const MuscoRun gait =
      runMusco("info \"" + test::sourcePath("data/gait10dof18musc/subject01_walk_grf.xml") + "\"");
  EXPECT_NE(gait.out.find("    force   '1_ground_force_v' -> 1_ground_force_vx, 1_ground_force_vy, "
                          "1_ground_force_vz\n"),
            std::string::npos)
      << gait.out;
}

TEST(InfoCommand, KindIsJudgedByContent) {
  TempDir dir;
  std::filesystem::copy_file(test::sourcePath("data/gait10dof18musc/subject01_walk_IK.mot"),
                             dir.file("table.xml"));
  const MuscoRun table = runMusco("info \"" + dir.file("table.xml") + "\"");
  EXPECT_EQ(table.exitCode, 0) << table.err;
  EXPECT_EQ(fieldValue(table.out, "rows"), test::rawTableFacts(dir.file("table.xml")).rows);

  std::filesystem::copy_file(test::sourcePath("data/rajagopal18/subject_walk_armless_grfs.mot"),
                             dir.file("subject_walk_armless_grfs.mot"));
  std::filesystem::copy_file(
      test::sourcePath("data/rajagopal18/subject_walk_armless_external_loads.xml"),
      dir.file("loads.txt"));
  const MuscoRun loads = runMusco("info \"" + dir.file("loads.txt") + "\"");
  EXPECT_EQ(loads.exitCode, 0) << loads.err;
  EXPECT_EQ(fieldValue(loads.out, "forces"), 2);

  // A model goes to the model summary, not to the "unknown XML" error.
  const MuscoRun model =
      runMusco("info \"" + test::sourcePath("models/gait10dof18musc/gait10dof18musc.osim") + "\"");
  EXPECT_NE(model.exitCode, 2) << model.err;
  EXPECT_EQ(model.err.find("expected a table"), std::string::npos) << model.err;
}

TEST(InfoCommand, BadInputExitsWith2AndSaysWhy) {
  TempDir dir;
  const MuscoRun none = runMusco("info \"" + dir.file("absent.sto") + "\"");
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.err.find("absent.sto: file not found"), std::string::npos) << none.err;

  const std::string ragged =
      dir.write("ragged.sto", "version=1\nendheader\ntime\ta\tb\n0\t1\t2\n1\t2\n");
  const MuscoRun bad = runMusco("info \"" + ragged + "\"");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("ragged.sto:5: expected 3 values (one per column label), found 2"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(bad.out, "");

  const MuscoRun setup =
      runMusco("info \"" +
               test::sourcePath("data/gait10dof18musc/reference/static_optimization/"
                                "staticoptimization_spring_Setup.xml") +
               "\"");
  EXPECT_EQ(setup.exitCode, 2);
  EXPECT_NE(setup.err.find("found an XML document of <AnalyzeTool>"), std::string::npos)
      << setup.err;

  dir.write("grf.mot", "version=1\nendheader\ntime\tF_vx\tF_vy\tF_vz\n0\t1\t2\t3\n");
  const std::string xml =
      dir.write("loads.xml",
                "<OpenSimDocument Version=\"40000\"><ExternalLoads><objects>\n"
                "<ExternalForce name=\"right\"><applied_to_body>calcn_r</applied_to_body>"
                "<force_identifier>ground_force_v</force_identifier></ExternalForce>\n"
                "</objects><datafile>grf.mot</datafile></ExternalLoads></OpenSimDocument>\n");
  const MuscoRun missing = runMusco("info \"" + xml + "\"");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("loads.xml:2: ExternalForce 'right': force_identifier "
                             "'ground_force_v' matches 0 columns"),
            std::string::npos)
      << missing.err;

  const MuscoRun noFile = runMusco("info");
  EXPECT_EQ(noFile.exitCode, 2);
}

}  // namespace
}  // namespace musco

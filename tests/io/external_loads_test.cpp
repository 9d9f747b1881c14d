#include "io/external_loads.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "io_test_util.hpp"

namespace musco {
namespace {

using test::TempDir;

struct SampleLoads {
  const char* xml;
  int version;
  const char* rightName;
  const char* rightForce;  // force identifier of the first force
  const char* leftForce;
};

class ExternalLoadsSample : public ::testing::TestWithParam<SampleLoads> {};

TEST_P(ExternalLoadsSample, ReadsForcesAndResolvesColumns) {
  const SampleLoads& s = GetParam();
  const ExternalLoads loads = readExternalLoads(test::sourcePath(s.xml));
  EXPECT_EQ(loads.documentVersion, s.version);
  ASSERT_EQ(loads.forces.size(), 2u);
  EXPECT_EQ(loads.forces[0].name, s.rightName);
  EXPECT_EQ(loads.forces[0].appliedToBody, "calcn_r");
  EXPECT_EQ(loads.forces[1].appliedToBody, "calcn_l");
  EXPECT_EQ(loads.forces[0].forceIdentifier, s.rightForce);
  EXPECT_EQ(loads.forces[1].forceIdentifier, s.leftForce);
  for (const ExternalForceSpec& f : loads.forces) {
    SCOPED_TRACE(f.name);
    EXPECT_TRUE(f.appliesForce);
    EXPECT_EQ(f.forceExpressedInBody, "ground");
    EXPECT_EQ(f.pointExpressedInBody, "ground");
    ASSERT_TRUE(f.hasForce() && f.hasPoint() && f.hasTorque());
    const char* axes[] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const auto& labels = loads.data.labels;
      EXPECT_EQ(labels[static_cast<size_t>(f.forceColumns[k])], f.forceIdentifier + axes[k]);
      EXPECT_EQ(labels[static_cast<size_t>(f.pointColumns[k])], f.pointIdentifier + axes[k]);
      EXPECT_EQ(labels[static_cast<size_t>(f.torqueColumns[k])], f.torqueIdentifier + axes[k]);
    }
  }
  const test::RawTableFacts raw = test::rawTableFacts(loads.dataFile);
  std::cout << loads.dataFile << ": " << loads.data.numRows()
            << " rows, t = " << loads.data.time.front() << " .. " << loads.data.time.back() << "\n";
  EXPECT_EQ(loads.data.numRows(), raw.rows);
  EXPECT_EQ(loads.data.time.back(), raw.lastTime);
}

INSTANTIATE_TEST_SUITE_P(
    Samples, ExternalLoadsSample,
    ::testing::Values(SampleLoads{"data/gait10dof18musc/subject01_walk_grf.xml", 30000, "right",
                                  "ground_force_v", "1_ground_force_v"},
                      SampleLoads{
                          "data/gait10dof18musc/reference/static_optimization/externalForces.xml",
                          40000, "RightForce", "ground_force_v", "l_ground_force_v"},
                      SampleLoads{"data/rajagopal18/subject_walk_armless_external_loads.xml", 30000,
                                  "Right_GRF", "ground_force_r_v", "ground_force_l_v"},
                      SampleLoads{"data/rajagopal80/grf_walk.xml", 30000, "Right_GRF",
                                  "ground_force_r_v", "ground_force_l_v"}));

const char* kGrf =
    "grf\nversion=1\ninDegrees=yes\nendheader\n"
    "time\tF_vx\tF_vy\tF_vz\tF_px\tF_py\tF_pz\tT_x\tT_y\tT_z\n"
    "0\t1\t2\t3\t4\t5\t6\t7\t8\t9\n0.1\t1\t2\t3\t4\t5\t6\t7\t8\t9\n";

std::string forceXml(const std::string& version, const std::string& forceBody,
                     const std::string& datafile = "<datafile>grf.mot</datafile>") {
  return "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"" + version +
         "\">\n<ExternalLoads name=\"loads\">\n"
         "<defaults><ExternalForce name=\"default\"><applied_to_body>x</applied_to_body>"
         "</ExternalForce></defaults>\n<objects>\n<ExternalForce name=\"f\">\n" +
         forceBody + "</ExternalForce>\n</objects>\n" + datafile +
         "\n</ExternalLoads>\n</OpenSimDocument>\n";
}

const char* kForceBody =
    "<applied_to_body> calcn_r </applied_to_body>\n"
    "<force_identifier> F_v </force_identifier>\n"
    "<point_identifier> F_p </point_identifier>\n"
    "<torque_identifier>T_</torque_identifier>\n";

TEST(ExternalLoads, Version20302PaddedValuesDefaultsAndDisabled) {
  TempDir dir;
  dir.write("grf.mot", kGrf);
  const std::string xml = dir.write(
      "loads.xml", forceXml("20302", std::string("<isDisabled> true </isDisabled>\n") + kForceBody,
                            "<datafile> grf.mot </datafile>"));
  const ExternalLoads loads = readExternalLoads(xml);
  EXPECT_EQ(loads.documentVersion, 20302);
  ASSERT_EQ(loads.forces.size(), 1u);  // <defaults> is not an object
  const ExternalForceSpec& f = loads.forces[0];
  EXPECT_FALSE(f.appliesForce);
  EXPECT_EQ(f.appliedToBody, "calcn_r");
  EXPECT_EQ(f.forceExpressedInBody, "ground");  // default
  EXPECT_EQ(f.forceIdentifier, "F_v");
  EXPECT_EQ(f.forceColumns, (std::array<Eigen::Index, 3>{0, 1, 2}));
  EXPECT_EQ(f.pointColumns, (std::array<Eigen::Index, 3>{3, 4, 5}));
  EXPECT_EQ(f.torqueColumns, (std::array<Eigen::Index, 3>{6, 7, 8}));
  EXPECT_EQ(f.line, 6);
  EXPECT_TRUE(loads.data.inDegrees);  // read raw: the meaningless flag is not applied
  EXPECT_EQ(loads.data.data(0, 0), 1.0);
}

TEST(ExternalLoads, AppliesForceAndOptionalPointAndTorque) {
  TempDir dir;
  dir.write("grf.mot", kGrf);
  const ExternalLoads loads = readExternalLoads(
      dir.write("loads.xml", forceXml("40000",
                                      "<appliesForce>false</appliesForce>\n"
                                      "<applied_to_body>calcn_r</applied_to_body>\n"
                                      "<force_identifier>F_v</force_identifier>\n")));
  EXPECT_FALSE(loads.forces[0].appliesForce);
  EXPECT_TRUE(loads.forces[0].hasForce());
  EXPECT_FALSE(loads.forces[0].hasPoint());
  EXPECT_FALSE(loads.forces[0].hasTorque());
}

TEST(ExternalLoads, BadInput) {
  TempDir dir;
  dir.write("grf.mot", kGrf);
  EXPECT_INPUT_ERROR(readExternalLoads(dir.file("none.xml")),
                     {"none.xml", "ExternalLoads file not found"});
  EXPECT_INPUT_ERROR(
      readExternalLoads(dir.write("bad.xml", "<OpenSimDocument>\n<ExternalLoads>\n</Oops>\n")),
      {"bad.xml:3:", "malformed XML"});
  EXPECT_INPUT_ERROR(
      readExternalLoads(dir.write("model.xml", "<OpenSimDocument>\n<Model/>\n</OpenSimDocument>")),
      {"model.xml:1:", "expected an <ExternalLoads> element", "found <Model>"});
  EXPECT_INPUT_ERROR(
      readExternalLoads(dir.write(
          "missingcol.xml", forceXml("30000",
                                     "<applied_to_body>calcn_r</applied_to_body>\n"
                                     "<force_identifier>ground_force_v</force_identifier>\n"))),
      {"missingcol.xml:6:", "ExternalForce 'f'", "force_identifier 'ground_force_v'",
       "matches 0 columns of", "grf.mot", "expected exactly 3",
       "The columns are: time, F_vx, F_vy"});
  EXPECT_INPUT_ERROR(
      readExternalLoads(
          dir.write("six.xml", forceXml("30000",
                                        "<applied_to_body>calcn_r</applied_to_body>\n"
                                        "<force_identifier>F_</force_identifier>\n"))),
      {"six.xml:6:", "force_identifier 'F_' matches 6 columns", "(F_vx, F_vy, F_vz, F_px"});
  EXPECT_INPUT_ERROR(readExternalLoads(dir.write("nodata.xml", forceXml("30000", kForceBody, ""))),
                     {"nodata.xml:3:", "<datafile> is missing or empty"});
  EXPECT_INPUT_ERROR(
      readExternalLoads(
          dir.write("absent.xml", forceXml("30000", kForceBody, "<datafile>gone.mot</datafile>"))),
      {"absent.xml:13:", "<datafile> 'gone.mot': GRF table not found", "gone.mot"});
  EXPECT_INPUT_ERROR(
      readExternalLoads(dir.write(
          "flag.xml",
          forceXml("30000", std::string("<isDisabled>maybe</isDisabled>\n") + kForceBody))),
      {"flag.xml:7:", "ExternalForce 'f'", "<isDisabled> expected true or false, found 'maybe'"});
  EXPECT_INPUT_ERROR(
      readExternalLoads(
          dir.write("nobody.xml", forceXml("30000", "<force_identifier>F_v</force_identifier>"))),
      {"nobody.xml:6:", "<applied_to_body> is missing or empty"});
  EXPECT_INPUT_ERROR(readExternalLoads(dir.write(
                         "noid.xml", forceXml("30000", "<applied_to_body>b</applied_to_body>"))),
                     {"noid.xml:6:", "expected a <force_identifier> or a <torque_identifier>"});
  dir.write("ragged.mot", "version=1\nendheader\ntime\tF_vx\n0\t1\n0.1\n");
  EXPECT_INPUT_ERROR(
      readExternalLoads(dir.write(
          "ragged.xml", forceXml("30000", kForceBody, "<datafile>ragged.mot</datafile>"))),
      {"ragged.mot:5:", "expected 2 values"});
}

TEST(ExternalLoads, ValidateBodies) {
  TempDir dir;
  dir.write("grf.mot", kGrf);
  const std::string xml =
      dir.write("loads.xml", forceXml("40000",
                                      "<applied_to_body>./bodyset/calcn_r</applied_to_body>\n"
                                      "<force_expressed_in_body>nowhere</force_expressed_in_body>\n"
                                      "<point_expressed_in_body>/bodyset/tibia_r"
                                      "</point_expressed_in_body>\n"
                                      "<force_identifier>F_v</force_identifier>\n"));
  ExternalLoads loads = readExternalLoads(xml);
  validateBodies(loads, {"pelvis", "tibia_r", "calcn_r"});
  EXPECT_EQ(loads.forces[0].appliedToBody, "calcn_r");
  EXPECT_EQ(loads.forces[0].forceExpressedInBody, "ground");  // unknown: ground, with a warning
  EXPECT_EQ(loads.forces[0].pointExpressedInBody, "tibia_r");

  ExternalLoads unknown = readExternalLoads(xml);
  EXPECT_INPUT_ERROR(validateBodies(unknown, {"pelvis", "calcn_l"}),
                     {"loads.xml:6:", "ExternalForce 'f'", "applied_to_body './bodyset/calcn_r'",
                      "not a body of the model", "ground, pelvis, calcn_l"});
}

}  // namespace
}  // namespace musco

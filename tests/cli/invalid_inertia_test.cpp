// A model with an invalid inertia loads in every command, as OpenSim loads it: a warning names
// the body and the sphere inertia used (io/osim_inertia.hpp), and inverse dynamics and static
// optimization give exactly what the same model gives with that sphere written in. The model is
// the bundled rajagopal80 one (OpenSim 4 syntax, so the file's digits are used as written) with
// toes_r's Iyy raised above Ixx + Izz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "run_musco.hpp"

namespace musco {
namespace {

using test::runMusco;
using test::TempDir;

const char* const kToesInertia =
    "<inertia>0.00028082399999999999 0.00036174900000000002 0.00036174900000000002 0 0 "
    "0</inertia>";

std::string withToesInertia(const std::string& model, const std::string& inertia) {
  std::string text = model;
  const size_t at = text.find(kToesInertia, text.find("<Body name=\"toes_r\">"));
  EXPECT_NE(at, std::string::npos);
  return text.replace(at, std::string(kToesInertia).size(), "<inertia>" + inertia + "</inertia>");
}

std::string dataRows(const std::string& path) {
  const std::string text = test::slurp(path);
  const size_t end = text.find("endheader");
  EXPECT_NE(end, std::string::npos) << path;
  return text.substr(end);
}

TEST(InvalidInertia, LoadsAsOpenSimDoesInEveryCommand) {
  TempDir dir;
  const std::string model =
      test::slurp(test::sourcePath("models/rajagopal80/subject_walk_armless.osim"));
  const double ixx = 0.00028082399999999999, iyy = 0.0009, izz = 0.00036174900000000002;
  const double sphere = std::sqrt(ixx * ixx + iyy * iyy + izz * izz) / std::sqrt(3.0);
  char invalid[128], written[128];
  std::snprintf(invalid, sizeof invalid, "%.17g %.17g %.17g 0 0 0", ixx, iyy, izz);
  std::snprintf(written, sizeof written, "%.17g %.17g %.17g 0 0 0", sphere, sphere, sphere);
  const std::string bad = dir.write("invalid.osim", withToesInertia(model, invalid));
  const std::string good = dir.write("sphere.osim", withToesInertia(model, written));

  const test::MuscoRun info = runMusco("info " + bad);
  EXPECT_EQ(info.exitCode, 0) << info.err;
  EXPECT_NE(info.err.find("Body 'toes_r': invalid inertia"), std::string::npos) << info.err;
  EXPECT_NE(info.err.find(std::to_string(sphere).substr(0, 6)), std::string::npos) << info.err;
  EXPECT_NE(info.out.find("toes_r  mass"), std::string::npos);
  EXPECT_NE(info.out.find("replaced, as OpenSim does"), std::string::npos) << info.out;

  const std::string data = test::sourcePath("data/rajagopal80/");
  const std::string inputs = " --kinematics " + data + "coordinates.sto --external-loads " + data +
                             "grf_walk.xml --allow-extra-columns --t0 0.81 --t1 0.85";
  for (const std::string& which : {std::string("invalid"), std::string("sphere")}) {
    const std::string path = which == "invalid" ? bad : good;
    const test::MuscoRun id =
        runMusco("id --model " + path + inputs + " --output " + dir.file(which + "_id.sto"));
    EXPECT_EQ(id.exitCode, 0) << id.err;
    const test::MuscoRun so = runMusco("static-optimization --model " + path + inputs +
                                       " --reserves 10 --output-prefix " + dir.file(which));
    EXPECT_EQ(so.exitCode, 0) << so.err;
    EXPECT_EQ(which == "invalid", so.err.find("toes_r") != std::string::npos) << so.err;
  }
  EXPECT_EQ(dataRows(dir.file("invalid_id.sto")), dataRows(dir.file("sphere_id.sto")));
  EXPECT_EQ(dataRows(dir.file("invalid_force.sto")), dataRows(dir.file("sphere_force.sto")));
  EXPECT_EQ(dataRows(dir.file("invalid_activation.sto")),
            dataRows(dir.file("sphere_activation.sto")));
}

}  // namespace
}  // namespace musco

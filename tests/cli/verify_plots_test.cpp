// `--plots DIR` of `musco inverse --verify` and `musco verify` (issue 6): on the rajagopal18
// preset, the folder is created, every muscle has activation_<m>.svg and tendon_force_<m>.svg
// (solution markers + CVODES and IDAS lines, one polyline each, one point per grid time), and
// with --forward drift.svg has one polyline per balanced coordinate plus the two ±1 threshold
// lines. Every file parses as XML; nothing else is left in the folder. A file given as the
// folder is refused before anything is computed; --plots needs --verify on `musco inverse`.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <set>
#include <sstream>

#include "run_musco.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::sourcePath;
using test::TempDir;

struct Svg {
  std::vector<size_t> points;  ///< per polyline
  std::vector<std::string> labels, texts;
};

Svg parseSvg(const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  EXPECT_TRUE(parsed) << path << ": " << parsed.description();
  EXPECT_STREQ(doc.first_child().name(), "svg") << path;
  Svg svg;
  for (const pugi::xpath_node& n : doc.select_nodes("//polyline")) {
    std::istringstream in(n.node().attribute("points").value());
    std::string pair;
    size_t count = 0;
    while (in >> pair) ++count;
    svg.points.push_back(count);
    svg.labels.emplace_back(n.node().attribute("data-label").value());
  }
  for (const pugi::xpath_node& n : doc.select_nodes("//text"))
    svg.texts.emplace_back(n.node().child_value());
  return svg;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::set<std::string> entries(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.insert(e.path().filename().string());
  return names;
}

TEST(VerifyPlots, Rajagopal18WritesEveryMuscleAndDrift) {
  TempDir dir;
  const std::string setup = sourcePath("examples/rajagopal18_inverse.toml");
  const std::string solution = dir.file("sol.sto"), report = dir.file("verify.json");
  const std::string plots = dir.file("plots/nested");  // parents created too
  const MuscoRun run = runMusco("inverse " + setup + " --output " + solution + " --verify " +
                                report + " --forward --plots " + plots + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  const nlohmann::json json = nlohmann::json::parse(test::slurp(report));
  const size_t grid = json.at("num_grid_points").get<size_t>();
  std::vector<std::string> muscles;
  for (const auto& [name, v] : json.at("cvodes").at("muscles").items()) muscles.push_back(name);
  ASSERT_EQ(muscles.size(), 18u);

  std::set<std::string> expected{"drift.svg"};
  for (const std::string& m : muscles) {
    for (const char* prefix : {"activation_", "tendon_force_"}) {
      const std::string name = prefix + m + ".svg";
      expected.insert(name);
      const std::string path = plots + "/" + name;
      ASSERT_TRUE(std::filesystem::exists(path)) << path;
      const Svg svg = parseSvg(path);
      ASSERT_EQ(svg.points.size(), 3u) << path;
      EXPECT_EQ(svg.labels[0], "solution (grid points)");
      EXPECT_EQ(svg.labels[1], "CVODES replay (explicit)");
      EXPECT_EQ(svg.labels[2], "IDAS replay (implicit)");
      for (const size_t n : svg.points) EXPECT_EQ(n, grid) << path;  // the replays succeed
      EXPECT_TRUE(contains(svg.texts, "time (s)")) << path;
      EXPECT_TRUE(contains(svg.texts, std::string(prefix) == "activation_"
                                          ? "activation a"
                                          : "normalized tendon force F_T / F_max"))
          << path;
    }
  }
  EXPECT_EQ(entries(plots), expected);  // no temporary files left behind
  EXPECT_NE(run.out.find("plots: " + std::to_string(expected.size()) + " SVG files in " + plots),
            std::string::npos)
      << run.out;

  const nlohmann::json& forward = json.at("forward");
  const Svg drift = parseSvg(plots + "/drift.svg");
  const size_t coordinates = forward.at("drift_end").size();
  ASSERT_EQ(drift.points.size(), coordinates + 2);
  EXPECT_GT(coordinates, 0u);
  EXPECT_EQ(drift.points[coordinates], 2u);      // +1° / +1 cm
  EXPECT_EQ(drift.points[coordinates + 1], 2u);  // −1° / −1 cm
  // The open-loop preset falls (stopped): the rows after it are NaN and skipped.
  for (size_t e = 0; e < coordinates; ++e) {
    EXPECT_GE(drift.points[e], 1u);
    EXPECT_LE(drift.points[e], grid);
  }
  EXPECT_TRUE(contains(drift.texts, "q − q_ref (° rotational, cm translational)"));
  std::cout << "drift.svg: " << coordinates << " coordinates, " << drift.points[0] << " of " << grid
            << " grid points reached\n";

  // `musco verify` without --forward: the muscle figures only, into an existing folder.
  const std::string plain = dir.file("plain");
  std::filesystem::create_directory(plain);
  const MuscoRun verify = runMusco("verify " + setup + " --solution " + solution + " --output " +
                                   dir.file("v2.json") + " --plots " + plain + " --quiet");
  ASSERT_EQ(verify.exitCode, 0) << verify.out << verify.err;
  expected.erase("drift.svg");
  EXPECT_EQ(entries(plain), expected);
  EXPECT_NE(verify.out.find("plots: " + std::to_string(2 * muscles.size()) + " SVG files"),
            std::string::npos)
      << verify.out;

  // A file as the folder: refused before the replay, no report written.
  const MuscoRun bad = runMusco("verify " + setup + " --solution " + solution + " --output " +
                                dir.file("v3.json") + " --plots " + solution + " --quiet");
  EXPECT_EQ(bad.exitCode, 2) << bad.out << bad.err;
  EXPECT_NE(bad.err.find("not a folder"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("v3.json")));
}

TEST(VerifyPlots, InversePlotsNeedsVerify) {
  TempDir dir;
  const MuscoRun run =
      runMusco("inverse " + sourcePath("examples/rajagopal18_inverse.toml") + " --output " +
               dir.file("sol.sto") + " --plots " + dir.file("plots") + " --quiet");
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find("--verify"), std::string::npos) << run.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("plots")));
}

}  // namespace
}  // namespace musco

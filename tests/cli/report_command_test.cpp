// `musco report` (issue 15, item 1): the rajagopal18 preset's solution and its verification as
// one self-contained HTML page, rendered by headless Chromium (Debian's `chromium`, installed by
// tools/install-deps.sh): the rendered DOM holds one <svg> per muscle for activations and
// excitations, one per compliant tendon and one for the actuators, and the screenshot is a
// page-sized PNG that is not blank. Bad input is exit 2 with nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "run_musco.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::slurp;
using test::sourcePath;
using test::TempDir;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// Big-endian 32-bit integer at `at`.
uint32_t be32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
         (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}

const char* kChromium = "/usr/bin/chromium";
const char* kChromiumFlags = " --headless=new --no-sandbox --disable-gpu --hide-scrollbars";

TEST(ReportCommand, PresetSolutionAndVerificationRenderInChromium) {
  ASSERT_TRUE(std::filesystem::exists(kChromium))
      << "headless Chromium is needed: run tools/install-deps.sh";
  TempDir dir;
  const std::string solution = dir.file("sol.sto"), verify = dir.file("verify.json"),
                    html = dir.file("report.html");
  const std::string setup = sourcePath("examples/rajagopal18_inverse.toml");
  const std::string outputs = dir.file("outputs.sto");
  const MuscoRun solve = runMusco("inverse " + setup + " --output " + solution + " --outputs " +
                                  outputs + " --verify " + verify + " --quiet");
  ASSERT_EQ(solve.exitCode, 0) << solve.out << solve.err;
  const MuscoRun run = runMusco("report " + solution + " --outputs " + outputs + " --verify " +
                                verify + " --output " + html);
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;

  // The expected figures, counted from the solution itself.
  const Table sol = readTable(solution);
  int muscles = 0, tendons = 0;
  for (const std::string& label : sol.labels) {
    muscles += std::regex_match(label, std::regex("/forceset/[^/]+/activation"));
    tendons += std::regex_match(label, std::regex("/forceset/[^/]+/normalized_tendon_force"));
  }
  EXPECT_EQ(muscles, 18);
  EXPECT_EQ(tendons, 10);
  const Table out = readTable(outputs);
  int fibers = 0, coordinates = 0;
  for (const std::string& label : out.labels) {
    fibers += std::regex_match(label, std::regex("/forceset/[^|]+\\|normalized_fiber_length"));
    coordinates += std::regex_match(label, std::regex("[^|]+\\|net_generalized_force"));
  }
  EXPECT_EQ(fibers, 18);
  EXPECT_EQ(coordinates, 19);  // 23 less the welded subtalar and mtp joints
  // + the coordinates' values, the actuators' controls and the residuals of every coordinate
  const int figures = muscles + tendons + 1 + 1 + fibers + coordinates + 1;
  const std::string page = slurp(html);
  EXPECT_EQ(count(page, "<svg "), figures);
  EXPECT_EQ(count(page, "<figure class=\"plot"), figures);
  // Self-contained: no script, no external resource.
  EXPECT_EQ(page.find("<script"), std::string::npos);
  EXPECT_EQ(page.find("src="), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_NE(page.find("Verdict: <strong>pass</strong>"), std::string::npos);
  EXPECT_NE(page.find("<td>soleus_r</td>"), std::string::npos);  // the per-muscle replay table

  // Chromium's rendered DOM has every figure, each with its polylines drawn.
  const std::string dom = dir.file("dom.html");
  ASSERT_EQ(std::system((std::string(kChromium) + kChromiumFlags + " --dump-dom file://" + html +
                         " > " + dom + " 2>/dev/null")
                            .c_str()),
            0);
  const std::string rendered = slurp(dom);
  EXPECT_EQ(count(rendered, "<svg "), figures);
  EXPECT_EQ(count(rendered, "data-label=\"activation\""), muscles);
  EXPECT_EQ(count(rendered, "data-label=\"excitation\""), muscles);
  EXPECT_EQ(count(rendered, "data-label=\"activation\" points=\"\""), 0);  // none empty
  EXPECT_EQ(count(rendered, "data-label=\"muscles\""), coordinates);
  // reserve_pelvis_tilt: in its controls' figure and in pelvis_tilt's
  EXPECT_EQ(count(rendered, "data-label=\"reserve_pelvis_tilt\""), 2);

  // A screenshot of the page's first 1200 × 1600 pixels: a PNG of that size, not blank (a blank
  // white page compresses to well under 10 kB; the figures and tables to far more).
  const std::string png = dir.file("report.png");
  ASSERT_EQ(std::system((std::string(kChromium) + kChromiumFlags +
                         " --window-size=1200,1600 --screenshot=" + png + " file://" + html +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  const std::string image = slurp(png);
  ASSERT_GT(image.size(), 24u);
  EXPECT_EQ(image.substr(1, 3), "PNG");
  EXPECT_EQ(be32(image, 16), 1200u);
  EXPECT_EQ(be32(image, 20), 1600u);
  std::printf("report: %d figures, %zu bytes of HTML, screenshot %zu bytes\n", figures, page.size(),
              image.size());
  EXPECT_GT(image.size(), 50000u);
  // docs/report.md's figure: 161 kB (a blank page 9 kB), within 10 % (Chromium's PNG encoder
  // and fonts decide the last bytes).
  EXPECT_NEAR(static_cast<double>(image.size()), 161e3, 16.1e3);
}

/// The page's figures after the summary (the summary names the file, which differs).
std::string figuresOf(std::string page) {
  const size_t convergence = page.find("<section id=\"convergence\">");
  if (convergence != std::string::npos)
    page.erase(convergence, page.find("</section>", convergence) + 11 - convergence);
  const size_t summary = page.find("<section id=\"summary\">");
  if (summary == std::string::npos) return page;
  return page.substr(page.find("</section>", summary) + 10);
}

/// Points of the objective's convergence polyline, or -1 when there is none.
int convergencePoints(const std::string& page) {
  const std::string objective = "data-label=\"objective\" points=\"";
  const size_t at = page.find(objective);
  if (at == std::string::npos) return -1;
  const size_t begin = at + objective.size();
  return count(page.substr(begin, page.find('"', begin) - begin), ",");
}

TEST(ReportCommand, InverseWritesTheSamePageWithReport) {
  TempDir dir;
  const std::string setup = sourcePath("examples/rajagopal18_inverse.toml");
  const std::string solution = dir.file("sol.sto"), verify = dir.file("verify.json");
  const MuscoRun run = runMusco("inverse " + setup + " --output " + solution + " --verify " +
                                verify + " --report " + dir.file("inverse.html") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("report: " + dir.file("inverse.html")), std::string::npos) << run.out;
  // The same page from the written files (outputs recomputed by --outputs in a second run).
  const std::string outputs = dir.file("outputs.sto");
  ASSERT_EQ(runMusco("inverse " + setup + " --output " + dir.file("again.sto") + " --outputs " +
                     outputs + " --quiet")
                .exitCode,
            0);
  ASSERT_EQ(runMusco("report " + solution + " --outputs " + outputs + " --verify " + verify +
                     " --output " + dir.file("report.html"))
                .exitCode,
            0);
  const std::string fromInverse = slurp(dir.file("inverse.html"));
  const std::string fromReport = slurp(dir.file("report.html"));
  EXPECT_EQ(count(fromReport, "<svg "), 68);
  EXPECT_EQ(count(fromInverse, "<svg "), 68 + 2);  // + Ipopt's convergence, in memory only
  // Every other figure is the same, line for line (the summaries differ: the file's header has
  // more lines), and so is the verification.
  EXPECT_EQ(figuresOf(fromInverse), figuresOf(fromReport));
  // The run's options in the summary (a solution file does not hold them), as a setup file.
  EXPECT_NE(fromInverse.find("<pre class=\"run-options\">"), std::string::npos);
  EXPECT_NE(fromInverse.find("mesh-interval = 0.025"), std::string::npos);
  EXPECT_NE(fromInverse.find("subject_walk_armless_18musc.osim"), std::string::npos);
  EXPECT_EQ(fromReport.find("<pre class=\"run-options\">"), std::string::npos);
  // One point per iteration, the starting point included.
  const int iterations = std::stoi(readTable(solution).metadataValue("num_iterations").value());
  EXPECT_EQ(convergencePoints(fromInverse), iterations + 1);
  // A report path in a missing folder fails before the solve.
  const MuscoRun bad = runMusco("inverse " + setup + " --output " + dir.file("x.sto") +
                                " --report " + dir.file("none/r.html") + " --quiet");
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.sto")));
}

TEST(ReportCommand, TrackAndSolveWriteThePageWithTheirConvergence) {
  TempDir dir;
  // `musco track` (the torque-driven example: a fraction of a second) with its forward replay.
  const std::string track = dir.file("track.sto"), trackPage = dir.file("track.html");
  const MuscoRun run = runMusco("track " + sourcePath("examples/gait10dof_torque_track.toml") +
                                " --output " + track + " --outputs " + dir.file("outputs.sto") +
                                " --verify " + dir.file("verify.json") +
                                " --track-gains 1000,100 --report " + trackPage + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("report: " + trackPage), std::string::npos) << run.out;
  const std::string fromTrack = slurp(trackPage);
  const int iterations = std::stoi(readTable(track).metadataValue("num_iterations").value());
  EXPECT_EQ(convergencePoints(fromTrack), iterations + 1);
  EXPECT_NE(fromTrack.find("drift"), std::string::npos);                   // the replay's section
  EXPECT_NE(fromTrack.find("control-weight = 0.001"), std::string::npos);  // the run's options
  // Besides the convergence, the page `musco report` draws from the written files.
  const MuscoRun again =
      runMusco("report " + track + " --outputs " + dir.file("outputs.sto") + " --verify " +
               dir.file("verify.json") + " --output " + dir.file("report.html"));
  ASSERT_EQ(again.exitCode, 0) << again.err;
  const std::string fromReport = slurp(dir.file("report.html"));
  // No muscles: the coordinates, the actuators' controls and forces, the tracking errors.
  EXPECT_EQ(count(fromReport, "<svg "), 4);
  for (const char* section : {"coordinates", "actuators", "actuator-forces", "tracking-errors"})
    EXPECT_NE(fromReport.find("<section id=\"" + std::string(section) + "\">"), std::string::npos)
        << section;
  EXPECT_EQ(count(fromTrack, "<svg "), count(fromReport, "<svg ") + 2);
  EXPECT_EQ(figuresOf(fromTrack), figuresOf(fromReport));

  // `musco solve`: the swing-up's states, control and convergence.
  const std::string swing = dir.file("swing.sto"), solvePage = dir.file("solve.html");
  const MuscoRun solved = runMusco("solve " + sourcePath("examples/pendulum_swing_up_solve.toml") +
                                   " --output " + swing + " --report " + solvePage + " --quiet");
  ASSERT_EQ(solved.exitCode, 0) << solved.out << solved.err;
  const std::string fromSolve = slurp(solvePage);
  EXPECT_EQ(convergencePoints(fromSolve),
            std::stoi(readTable(swing).metadataValue("num_iterations").value()) + 1);
  EXPECT_NE(fromSolve.find("num-intervals = 30"), std::string::npos);  // the problem file
  for (const char* section : {"coordinates", "actuators", "convergence"})
    EXPECT_NE(fromSolve.find("<section id=\"" + std::string(section) + "\">"), std::string::npos)
        << section;
  // A report path in a missing folder fails before the solve, with nothing written.
  const MuscoRun bad =
      runMusco("solve " + sourcePath("examples/pendulum_swing_up_solve.toml") + " --output " +
               dir.file("x.sto") + " --report " + dir.file("none/r.html") + " --quiet");
  EXPECT_EQ(bad.exitCode, 2) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.sto")));
}

/// The smallest y pixel (the highest point) of the polyline whose label starts with `label`,
/// in the figure titled `title`.
double highestPoint(const std::string& page, const std::string& title, const std::string& label) {
  const size_t begin = page.find("<title>" + title + "</title>");
  const std::string svg = page.substr(begin, page.find("</svg>", begin) - begin);
  const size_t at = svg.find("data-label=\"" + label);
  EXPECT_NE(at, std::string::npos) << title << ": " << label;
  if (at == std::string::npos) return NAN;
  const size_t p = svg.find("points=\"", at) + 8;
  std::istringstream points(svg.substr(p, svg.find('"', p) - p));
  double lowest = INFINITY, x, y;
  char comma;
  while (points >> x >> comma >> y) lowest = std::min(lowest, y);
  return lowest;
}

TEST(ReportCommand, EmgIsDrawnOverItsMuscleScaledToTheActivationsPeak) {
  TempDir dir;
  const std::string moco =
      sourcePath("data/rajagopal18/reference/std_testMocoInverse_subject_18musc_solution.sto");
  Table emg;  // 1000 Hz over more than the solution's 0.45–1 s
  emg.labels = {"soleus", "tib_ant_l", "other"};
  emg.data.resize(701, 3);
  for (int i = 0; i <= 700; ++i) {
    const double t = 0.4 + 0.001 * i;
    emg.time.push_back(t);
    emg.data(i, 0) = 3 + std::sin(20 * t);
    emg.data(i, 1) = 5 * std::exp(-std::pow((t - 0.7) / 0.05, 2));
    emg.data(i, 2) = 0;  // silent
  }
  const std::string emgFile = dir.file("emg.sto"), html = dir.file("r.html");
  writeTable(emgFile, emg);
  const MuscoRun run = runMusco("report " + moco + " --emg " + emgFile +
                                " --emg-map soleus=soleus_r --output " + html);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::string page = slurp(html);
  EXPECT_EQ(count(page, "data-label=\"EMG soleus\""), 1);
  EXPECT_EQ(count(page, "data-label=\"EMG tib_ant_l"), 1);  // named as the muscle
  EXPECT_EQ(count(page, "data-label=\"EMG other"), 0);
  // Every url(#id) the page uses (clip paths, the EMG's circle markers) names an element of it.
  const std::regex reference(R"(url\(#([^)]+)\))");
  int references = 0;
  for (std::sregex_iterator it(page.begin(), page.end(), reference), end; it != end; ++it) {
    ++references;
    EXPECT_NE(page.find("id=\"" + (*it)[1].str() + "\""), std::string::npos) << (*it)[1];
  }
  EXPECT_GE(references, 30 + 2 * 3);  // a clip path per figure, 3 markers per EMG series
  EXPECT_EQ(count(page, "marker-mid=\"url(#marker-"), 2);
  for (const char* m : {"soleus_r", "tib_ant_l"}) {
    const double activation = highestPoint(page, m, "activation");
    const double overlay = highestPoint(page, m, "EMG");
    EXPECT_NEAR(overlay, activation, 0.011) << m;  // pixels, printed to 2 decimals
  }
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {" --emg-map nosuch=soleus_r", "emg.sto: channel 'nosuch': not in the EMG table"},
      {" --emg-map soleus=nosuch", "--emg-map 'soleus=nosuch': the solution has no muscle"},
      {" --emg-map soleus", "--emg-map 'soleus': expected CHANNEL=MUSCLE"},
      {" --emg-map other=soleus_l", "emg.sto: channel 'other': no positive value"},
  };
  for (const Case& c : cases) {
    std::filesystem::remove(html);
    const MuscoRun bad =
        runMusco("report " + moco + " --emg " + emgFile + c.arguments + " --output " + html);
    EXPECT_EQ(bad.exitCode, 2) << c.arguments << "\n" << bad.err;
    EXPECT_NE(bad.err.find(c.message), std::string::npos) << c.arguments << "\n" << bad.err;
    EXPECT_FALSE(std::filesystem::exists(html)) << c.arguments;
  }
}

TEST(ReportCommand, PngWritesEveryFigureAsAnImage) {
  TempDir dir;
  const std::string moco =
      sourcePath("data/rajagopal18/reference/std_testMocoInverse_subject_18musc_solution.sto");
  const std::string png = dir.file("png"), html = dir.file("r.html");
  const MuscoRun run = runMusco("report " + moco + " --png " + png + " --output " + html);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(png)) {
    ++files;
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.rfind(".musco-", 0), std::string::npos) << "a temporary file is left";
    const std::string image = slurp(entry.path().string());
    ASSERT_GT(image.size(), 24u) << name;
    EXPECT_EQ(image.substr(1, 3), "PNG") << name;
    EXPECT_EQ(be32(image, 16), 760u) << name;  // the SVG's own width
    EXPECT_GT(image.size(), 5000u) << name;    // axes, labels and lines, not a blank image
  }
  EXPECT_EQ(files, count(slurp(html), "<svg "));
  for (const char* name :
       {"activations_soleus_r.png", "tendon-forces_soleus_r.png", "actuators.png"})
    EXPECT_TRUE(std::filesystem::exists(png + "/" + name)) << name;
  // A file where the folder should be: exit 2, nothing written.
  const std::string notFolder = dir.write("file", "x");
  std::filesystem::remove(html);
  const MuscoRun bad = runMusco("report " + moco + " --png " + notFolder + " --output " + html);
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("--png " + notFolder + ": not a folder"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(html));
}

TEST(ReportCommand, BadInputIsExitTwoWithNothingWritten) {
  TempDir dir;
  const std::string html = dir.file("report.html");
  const std::string notJson = dir.write("verify.json", "{ not json");
  const std::string noPass = dir.write("other.json", "{\"a\": 1}");
  const std::string moco =
      sourcePath("data/rajagopal18/reference/std_testMocoInverse_subject_18musc_solution.sto");
  const std::string id = sourcePath("data/gait10dof18musc/reference/subject01_walk_ID.sto");
  struct Case {
    std::string arguments, message;
  };
  const Case cases[] = {
      {dir.file("missing.sto"), "missing.sto"},
      {id, "subject01_walk_ID.sto: no /forceset/<muscle>/activation"},
      {moco + " --verify " + notJson, "verify.json: not a JSON verification report"},
      {moco + " --verify " + noPass, "other.json: not a verification report of musco verify"},
      {moco + " --verify " + dir.file("none.json"), "none.json: cannot open the file"},
  };
  for (const Case& c : cases) {
    const MuscoRun run = runMusco("report " + c.arguments + " --output " + html);
    EXPECT_EQ(run.exitCode, 2) << c.arguments << "\n" << run.out << run.err;
    EXPECT_NE(run.err.find(c.message), std::string::npos) << c.arguments << "\n" << run.err;
    EXPECT_FALSE(std::filesystem::exists(html)) << c.arguments;
  }
  // Moco's own solution file is a solution too.
  const MuscoRun run = runMusco("report " + moco + " --output " + html);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(count(slurp(html), "<svg "), 18 + 10 + 1 + 1);
}

}  // namespace
}  // namespace musco

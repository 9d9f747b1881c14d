// svg_plot: the document parses as XML, has one polyline per series with one point per finite
// sample (NaN skipped), axis labels, title and legend, and stays finite for degenerate data.
#include "verify/svg_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <pugixml.hpp>
#include <sstream>

#include "common/error.hpp"

namespace musco {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

size_t countPoints(const pugi::xml_node& polyline) {
  std::istringstream in(polyline.attribute("points").value());
  std::string pair;
  size_t n = 0;
  while (in >> pair) {
    const size_t comma = pair.find(',');
    EXPECT_NE(comma, std::string::npos) << pair;
    EXPECT_TRUE(std::isfinite(std::stod(pair.substr(0, comma)))) << pair;
    EXPECT_TRUE(std::isfinite(std::stod(pair.substr(comma + 1)))) << pair;
    ++n;
  }
  return n;
}

std::vector<pugi::xml_node> polylines(const pugi::xml_document& doc) {
  std::vector<pugi::xml_node> nodes;
  for (const pugi::xpath_node& n : doc.select_nodes("//polyline")) nodes.push_back(n.node());
  return nodes;
}

bool hasText(const pugi::xml_document& doc, const std::string& text) {
  for (const pugi::xpath_node& n : doc.select_nodes("//text"))
    if (n.node().child_value() == text) return true;
  return false;
}

TEST(SvgPlot, ParsesWithOnePolylinePerSeriesAndLabels) {
  PlotFigure f;
  f.title = "soleus_r: activation";
  f.xLabel = "time (s)";
  f.yLabel = "activation a <&>";
  f.series.push_back({"solution",
                      {0, 0.1, 0.2, 0.3, 0.4},
                      {0.1, 0.2, kNaN, 0.25, 0.3},
                      PlotSeries::Style::Markers,
                      "#000",
                      false});
  f.series.push_back({"CVODES",
                      {0, 0.1, 0.2, 0.3, 0.4, 0.5},
                      {0.1, 0.2, 0.22, 0.25, 0.3, 0.31},
                      PlotSeries::Style::Line,
                      "",
                      false});
  f.series.push_back({"IDAS", {0, 0.1, 0.2}, {0.1, kNaN, kNaN}, PlotSeries::Style::Line, "", true});
  const std::string svg = renderSvg(f);
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_string(svg.c_str());
  ASSERT_TRUE(parsed) << parsed.description() << "\n" << svg;
  EXPECT_STREQ(doc.first_child().name(), "svg");
  const std::vector<pugi::xml_node> lines = polylines(doc);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(countPoints(lines[0]), 4u);  // one NaN skipped
  EXPECT_EQ(countPoints(lines[1]), 6u);
  EXPECT_EQ(countPoints(lines[2]), 1u);
  EXPECT_STREQ(lines[0].attribute("data-label").value(), "solution");
  EXPECT_STREQ(lines[0].attribute("stroke").value(), "none");
  EXPECT_FALSE(lines[0].attribute("marker-mid").empty());
  EXPECT_STREQ(lines[2].attribute("stroke-dasharray").value(), "6 4");
  EXPECT_TRUE(hasText(doc, "time (s)"));
  EXPECT_TRUE(hasText(doc, "activation a <&>"));  // escaped in the file, restored by the parser
  EXPECT_TRUE(hasText(doc, "soleus_r: activation"));
  for (const char* label : {"solution", "CVODES", "IDAS"}) EXPECT_TRUE(hasText(doc, label));
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
  // Tick labels on both axes: 0 on x (the range starts at 0), 0.5 at the end.
  EXPECT_TRUE(hasText(doc, "0.0")) << svg;
  EXPECT_TRUE(hasText(doc, "0.5")) << svg;
}

// The figure grows to its longest legend label (text from x = 590 px, ~6.1 px a character at
// font-size 12, measured on the report's PNGs) and is 760 px when the labels fit.
TEST(SvgPlot, WideEnoughForTheLongestLegendLabel) {
  auto widthOf = [](const std::string& label) {
    PlotFigure f;
    f.series.push_back({label, {0, 1}, {0, 1}, PlotSeries::Style::Line, "", false});
    pugi::xml_document doc;
    const std::string svg = renderSvg(f);
    EXPECT_TRUE(doc.load_string(svg.c_str()));
    return doc.first_child().attribute("width").as_double();
  };
  EXPECT_EQ(widthOf("net (muscles + actuators)"), 760);
  const std::string longest = "reserve_jointset_ground_pelvis_pelvis_tilt";
  EXPECT_GE(widthOf(longest), 590 + 6.1 * static_cast<double>(longest.size()) + 5);
  EXPECT_GT(widthOf("/jointset/ground_pelvis/pelvis_tilt/value|tracking_error (rad)"),
            widthOf(longest));
}

TEST(SvgPlot, DegenerateDataStayFinite) {
  PlotFigure f;
  f.title = "t";
  f.xLabel = "x";
  f.yLabel = "y";
  f.series.push_back({"constant", {1, 1, 1}, {2, 2, 2}, PlotSeries::Style::Line, "", false});
  f.series.push_back({"empty", {}, {}, PlotSeries::Style::Markers, "", false});
  f.series.push_back({"all NaN", {0, 1}, {kNaN, kNaN}, PlotSeries::Style::Line, "", false});
  const std::string svg = renderSvg(f);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(svg.c_str())) << svg;
  const std::vector<pugi::xml_node> lines = polylines(doc);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(countPoints(lines[0]), 3u);
  EXPECT_EQ(countPoints(lines[1]), 0u);
  EXPECT_EQ(countPoints(lines[2]), 0u);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);

  PlotFigure none;
  ASSERT_TRUE(doc.load_string(renderSvg(none).c_str()));
  EXPECT_TRUE(polylines(doc).empty());
}

TEST(SvgPlot, MismatchedSeriesSizesThrow) {
  PlotFigure f;
  f.title = "fig";
  f.series.push_back({"bad", {0, 1}, {0}, PlotSeries::Style::Line, "", false});
  try {
    renderSvg(f);
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'bad' has 2 x values but 1 y values"), std::string::npos)
        << e.what();
  }
}

TEST(SvgPlot, NiceTicksCoverTheRange) {
  const std::vector<double> t = calcNiceTicks(0.45, 1.0);
  ASSERT_GE(t.size(), 2u);
  EXPECT_LE(t.front(), 0.45);
  EXPECT_GE(t.back(), 1.0);
  EXPECT_NEAR(t[1] - t[0], 0.1, 1e-12);
  const std::vector<double> s = calcNiceTicks(-3e-4, 7e-4);
  EXPECT_NEAR(s[1] - s[0], 2e-4, 1e-15);
  EXPECT_LE(s.size(), 8u);
}

}  // namespace
}  // namespace musco

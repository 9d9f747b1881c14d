#include "verify/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "common/error.hpp"

namespace musco {
namespace {

constexpr double kWidth = 760, kPlotHeight = 340;
constexpr double kLeft = 80, kTop = 40, kPlotWidth = 460, kBottom = 60, kLegendGap = 20;
constexpr double kLegendRow = 18;
// The legend, right of the plot area: its symbols from kLegendX, its labels from kLegendTextX.
constexpr double kLegendX = kLeft + kPlotWidth + kLegendGap, kLegendTextX = kLegendX + 30;

const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

/// The width a label takes at font-size 12 sans-serif, estimated on the generous side so it
/// fits (DejaVu Sans, measured on the report's PNGs: ~6.1 px a lower-case letter, digit or
/// underscore; upper case and m, w up to ~8 px). One count per UTF-8 character.
double estimateTextWidth(const std::string& text) {
  double width = 0;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte
    width += (std::isupper(c) || c == 'm' || c == 'w' || c >= 0x80) ? 8.0 : 6.4;
  }
  return width;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  /// An empty range becomes [0, 1]; a single value v becomes v ± max(|v|·0.1, 0.5)·… so the
  /// mapping never divides by zero.
  void widen() {
    if (!(lo <= hi)) {
      lo = 0;
      hi = 1;
    } else if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
      const double pad = std::abs(lo) > 0 ? 0.1 * std::abs(lo) : 0.5;
      lo -= pad;
      hi += pad;
    }
  }
};

/// Tick label: as many decimals as the step needs, "-0" printed as "0".
std::string formatTick(double v, double step) {
  if (std::abs(v) < 1e-9 * step) v = 0;
  const double magnitude = std::max(std::abs(v), step);
  if (magnitude >= 1e5 || step < 1e-4) return fmt::format("{:.3g}", v);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fmt::format("{:.{}f}", v, decimals);
}

}  // namespace

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<double> calcNiceTicks(double lo, double hi, int target) {
  MUSCO_ASSERT(std::isfinite(lo) && std::isfinite(hi) && lo < hi && target > 0);
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * power;
  for (const double f : {1.0, 2.0, 5.0})
    if (f * power >= raw * (1 - 1e-9)) {
      step = f * power;
      break;
    }
  const double first = std::floor(lo / step + 1e-9) * step;
  const double last = std::ceil(hi / step - 1e-9) * step;
  std::vector<double> ticks;
  for (int i = 0; first + i * step <= last + 0.5 * step; ++i) ticks.push_back(first + i * step);
  return ticks;
}

std::string renderSvg(const PlotFigure& figure) {
  Range xr, yr;
  for (const PlotSeries& s : figure.series) {
    if (s.x.size() != s.y.size())
      throw Error(fmt::format("plot '{}': series '{}' has {} x values but {} y values",
                              figure.title, s.label, s.x.size(), s.y.size()));
    for (size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xr.add(s.x[i]);
        yr.add(s.y[i]);
      }
  }
  xr.widen();
  yr.widen();
  const std::vector<double> xTicks = calcNiceTicks(xr.lo, xr.hi);
  const std::vector<double> yTicks = calcNiceTicks(yr.lo, yr.hi);
  const double x0 = xTicks.front(), x1 = xTicks.back(), y0 = yTicks.front(), y1 = yTicks.back();
  const double xStep = xTicks[1] - xTicks[0], yStep = yTicks[1] - yTicks[0];
  const auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * kPlotWidth; };
  const auto py = [&](double y) { return kTop + (y1 - y) / (y1 - y0) * kPlotHeight; };

  const double legendHeight = kLegendRow * static_cast<double>(figure.series.size()) + 10;
  const double height = kTop + std::max(kPlotHeight, legendHeight) + kBottom;
  // Wide enough for the longest legend label (a track solution's actuators are named like
  // reserve_jointset_ground_pelvis_pelvis_tilt, which a fixed 760 px cut to "…_pelv").
  double labelWidth = 0;
  for (const PlotSeries& s : figure.series)
    labelWidth = std::max(labelWidth, estimateTextWidth(s.label));
  const double width = std::max(kWidth, std::ceil(kLegendTextX + labelWidth + 8));
  std::string svg = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\" font-family=\"sans-serif\" font-size=\"12\">\n"
      "<title>{2}</title>\n"
      "<defs>\n<clipPath id=\"plot-area\"><rect x=\"{3}\" y=\"{4}\" width=\"{5}\" "
      "height=\"{6}\"/></clipPath>\n",
      width, height, escapeXml(figure.title), kLeft, kTop, kPlotWidth, kPlotHeight);
  std::vector<std::string> colors;
  for (size_t i = 0; i < figure.series.size(); ++i) {
    const PlotSeries& s = figure.series[i];
    colors.push_back(s.color.empty() ? kPalette[i % kPaletteSize] : s.color);
    if (s.style == PlotSeries::Style::Markers)
      svg += fmt::format(
          "<marker id=\"marker-{0}\" viewBox=\"0 0 8 8\" refX=\"4\" refY=\"4\" markerWidth=\"8\" "
          "markerHeight=\"8\" markerUnits=\"userSpaceOnUse\"><circle cx=\"4\" cy=\"4\" r=\"3\" "
          "fill=\"none\" stroke=\"{1}\" stroke-width=\"1.2\"/></marker>\n",
          i, escapeXml(colors.back()));
  }
  svg += "</defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += fmt::format(
      "<text class=\"title\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n",
      kLeft + kPlotWidth / 2, kTop - 16, escapeXml(figure.title));

  // Grid, ticks and tick labels.
  svg += "<g class=\"axes\" stroke=\"#000\" stroke-width=\"1\">\n";
  for (const double t : xTicks)
    svg += fmt::format(
        "<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
        "<line x1=\"{0:.2f}\" y1=\"{2}\" x2=\"{0:.2f}\" y2=\"{3}\"/>\n",
        px(t), kTop, kTop + kPlotHeight, kTop + kPlotHeight + 5);
  for (const double t : yTicks)
    svg += fmt::format(
        "<line x1=\"{1}\" y1=\"{0:.2f}\" x2=\"{2}\" y2=\"{0:.2f}\" stroke=\"#ddd\"/>"
        "<line x1=\"{3}\" y1=\"{0:.2f}\" x2=\"{1}\" y2=\"{0:.2f}\"/>\n",
        py(t), kLeft, kLeft + kPlotWidth, kLeft - 5);
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\"/>\n</g>\n",
                     kLeft, kTop, kPlotWidth, kPlotHeight);
  svg += "<g class=\"tick-labels\">\n";
  for (const double t : xTicks)
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", px(t),
                       kTop + kPlotHeight + 19, formatTick(t, xStep));
  for (const double t : yTicks)
    svg += fmt::format("<text x=\"{}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", kLeft - 8,
                       py(t) + 4, formatTick(t, yStep));
  svg += "</g>\n";
  svg += fmt::format("<text class=\"x-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                     kLeft + kPlotWidth / 2, kTop + kPlotHeight + 42, escapeXml(figure.xLabel));
  svg += fmt::format(
      "<text class=\"y-label\" x=\"{0}\" y=\"{1}\" text-anchor=\"middle\" "
      "transform=\"rotate(-90 {0} {1})\">{2}</text>\n",
      22, kTop + kPlotHeight / 2, escapeXml(figure.yLabel));

  // Series: one polyline each, clipped to the plot area.
  svg += "<g class=\"series\" clip-path=\"url(#plot-area)\" fill=\"none\">\n";
  for (size_t i = 0; i < figure.series.size(); ++i) {
    const PlotSeries& s = figure.series[i];
    std::string points;
    for (size_t k = 0; k < s.x.size(); ++k)
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k]))
        points += fmt::format("{}{:.2f},{:.2f}", points.empty() ? "" : " ", px(s.x[k]), py(s.y[k]));
    if (s.style == PlotSeries::Style::Markers)
      svg += fmt::format(
          "<polyline data-label=\"{0}\" points=\"{1}\" stroke=\"none\" "
          "marker-start=\"url(#marker-{2})\" "
          "marker-mid=\"url(#marker-{2})\" marker-end=\"url(#marker-{2})\"/>\n",
          escapeXml(s.label), points, i);
    else
      svg += fmt::format(
          "<polyline data-label=\"{}\" points=\"{}\" stroke=\"{}\" stroke-width=\"1.5\"{}/>\n",
          escapeXml(s.label), points, escapeXml(colors[i]),
          s.dashed ? " stroke-dasharray=\"6 4\"" : "");
  }
  svg += "</g>\n";

  // Legend, right of the plot area.
  svg += "<g class=\"legend\">\n";
  const double lx = kLegendX;
  for (size_t i = 0; i < figure.series.size(); ++i) {
    const PlotSeries& s = figure.series[i];
    const double ly = kTop + 10 + kLegendRow * static_cast<double>(i);
    if (s.style == PlotSeries::Style::Markers)
      svg += fmt::format(
          "<circle cx=\"{}\" cy=\"{}\" r=\"3\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\"/>",
          lx + 12, ly, escapeXml(colors[i]));
    else
      svg += fmt::format(
          "<line x1=\"{0}\" y1=\"{2}\" x2=\"{1}\" y2=\"{2}\" stroke=\"{3}\" "
          "stroke-width=\"1.5\"{4}/>",
          lx, lx + 24, ly, escapeXml(colors[i]), s.dashed ? " stroke-dasharray=\"6 4\"" : "");
    svg += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", kLegendTextX, ly + 4,
                       escapeXml(s.label));
  }
  svg += "</g>\n</svg>\n";
  return svg;
}

}  // namespace musco

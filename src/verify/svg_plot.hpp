#pragma once
// A small self-contained SVG line-plot writer (issue 6, `--plots`): no external tools, one
// figure per file. A figure is a rectangle of data coordinates [xmin, xmax] × [ymin, ymax]
// mapped linearly onto the plot area,
//   px = left + (x − xmin)/(xmax − xmin)·width,   py = top + (ymax − y)/(ymax − ymin)·height,
// where the ranges cover every finite value of every series (a constant or empty range is
// widened so the mapping stays finite) and are rounded outward to "nice" ticks (1, 2, 5 ×
// 10^k, about six per axis). Each series is exactly one <polyline> (a marker series is a
// polyline without stroke whose vertices carry a circle marker), so a reader or a test finds
// series i as the i-th polyline. Points with a non-finite x or y are skipped; a series with no
// finite point is an empty polyline, still listed in the legend. Text is XML-escaped. The
// figure is 760 px wide, or wider when its longest legend label needs it (never cut).
#include <string>
#include <vector>

#include "verify/verify_export.hpp"

namespace musco {

struct PlotSeries {
  enum class Style { Line, Markers };
  std::string label;
  std::vector<double> x, y;  ///< same size
  Style style = Style::Line;
  std::string color;  ///< SVG colour; empty: the palette's next colour
  bool dashed = false;
};

struct PlotFigure {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
};

/// The figure as a complete SVG document. Throws Error when a series' x and y sizes differ.
MUSCO_VERIFY_API std::string renderSvg(const PlotFigure& figure);

/// `text` with & < > " ' as XML character references (for SVG and HTML text and attributes).
MUSCO_VERIFY_API std::string escapeXml(const std::string& text);

/// Tick positions covering [lo, hi] with a step of 1, 2 or 5 × 10^k, at most about `target` + 1
/// of them; the first ≤ lo and the last ≥ hi. lo < hi, both finite.
MUSCO_VERIFY_API std::vector<double> calcNiceTicks(double lo, double hi, int target = 6);

}  // namespace musco

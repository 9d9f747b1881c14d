#pragma once
// `musco report --png DIR`: every figure of the report also as a PNG, DIR/<section>_<name>.png
// (<name> the figure's title with every run of characters outside [A-Za-z0-9.-] made one '_';
// the one-figure sections are DIR/<section>.png), rasterised from the same SVG by librsvg's
// `rsvg-convert` (Debian's librsvg2-bin) at the SVG's own size (760 pixels wide). All files are
// converted under temporary names first and renamed only once every conversion succeeded, so a
// failure leaves none of them.
#include <string>
#include <vector>

#include "report/solution_figures.hpp"

namespace musco::cli {

/// Creates `dir` when missing. Throws InputError when `dir` is a file or cannot be created, and
/// Error when rsvg-convert cannot be run or fails. Returns the paths written.
std::vector<std::string> writePngFigures(const std::string& dir,
                                         const std::vector<ReportFigure>& figures);

/// The file name (without `.png`) of a figure.
std::string pngFileStem(const ReportFigure& figure);

}  // namespace musco::cli

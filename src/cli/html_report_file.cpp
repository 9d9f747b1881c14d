#include "cli/html_report_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "cli/png_export.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "report/convergence_figures.hpp"
#include "report/emg_overlay.hpp"
#include "report/html_report.hpp"
#include "report/solution_figures.hpp"

namespace musco::cli {
namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int writeHtmlReport(const std::string& path, const Table& solution, const ReportSources& sources) {
  std::vector<ReportFigure> figures = makeSolutionFigures(solution);
  if (sources.emg != nullptr)
    addEmgOverlays(
        figures, *sources.emg,
        matchEmgChannels(*sources.emg, activationFigureMuscles(figures), sources.emgMap));
  const auto append = [&](const std::vector<ReportFigure>& more) {
    figures.insert(figures.end(), more.begin(), more.end());
  };
  if (sources.outputs != nullptr) append(makeOutputsFigures(*sources.outputs));
  if (sources.history != nullptr) append(makeConvergenceFigures(*sources.history));
  const std::string verify =
      sources.verifyPath.empty() ? std::string() : readText(sources.verifyPath);
  const std::string html =
      renderHtmlReport(solution, figures, sources.verifyPath, verify, sources.runOptions);
  if (!sources.pngDir.empty()) writePngFigures(sources.pngDir, figures);
  writeFileAtomically(path, html);
  return static_cast<int>(figures.size());
}

void writeSolveReport(const std::string& path, const Table& solution, const SolveResult& result,
                      const Table* outputs, const std::string& verifyPath,
                      const std::string& runOptions) {
  ReportSources sources;
  sources.outputs = outputs;
  sources.verifyPath = result.success ? verifyPath : "";
  sources.history = &result.history;
  sources.runOptions = runOptions;
  writeHtmlReport(path, solution, sources);
  fmt::print("report: {}\n", path);
}

}  // namespace musco::cli

#include "cli/html_report_file.hpp"

#include <fstream>
#include <sstream>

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

int writeHtmlReport(const std::string& path, const Table& solution, const Table* outputs,
                    const std::string& verifyPath, const Table* emg, const std::string& emgMap,
                    const std::vector<IterationRecord>* history) {
  std::vector<ReportFigure> figures = makeSolutionFigures(solution);
  if (emg != nullptr)
    addEmgOverlays(figures, *emg, matchEmgChannels(*emg, activationFigureMuscles(figures), emgMap));
  if (outputs != nullptr) {
    const std::vector<ReportFigure> more = makeOutputsFigures(*outputs);
    figures.insert(figures.end(), more.begin(), more.end());
  }
  if (history != nullptr) {
    const std::vector<ReportFigure> more = makeConvergenceFigures(*history);
    figures.insert(figures.end(), more.begin(), more.end());
  }
  const std::string verify = verifyPath.empty() ? std::string() : readText(verifyPath);
  writeFileAtomically(path, renderHtmlReport(solution, figures, verifyPath, verify));
  return static_cast<int>(figures.size());
}

}  // namespace musco::cli

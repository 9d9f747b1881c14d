// `musco report SOLUTION [--outputs OUTPUTS.sto] [--verify REPORT.json] --output report.html`:
// one self-contained HTML page of a solution (summary, activations and excitations, tendon
// forces, actuator controls), its derived outputs (fiber lengths, net generalized forces and
// who supplies them, residuals) and its verification report (report/html_report.hpp).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/command_registry.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/table_reader.hpp"
#include "report/html_report.hpp"
#include "report/solution_figures.hpp"

namespace musco::cli {
namespace {

struct ReportOptions {
  std::string solution, outputs, verify, output;
};

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int runReport(const ReportOptions& o) {
  checkOutputPath(o.output);
  const Table solution = readTable(o.solution);
  std::vector<ReportFigure> figures = makeSolutionFigures(solution);
  if (!o.outputs.empty()) {
    const std::vector<ReportFigure> more = makeOutputsFigures(readTable(o.outputs));
    figures.insert(figures.end(), more.begin(), more.end());
  }
  const std::string verify = o.verify.empty() ? std::string() : readText(o.verify);
  writeFileAtomically(o.output, renderHtmlReport(solution, figures, o.verify, verify));
  fmt::print("report of {} ({} rows): {} figures{}\n", o.solution, solution.numRows(),
             figures.size(), o.verify.empty() ? "" : ", verification " + o.verify);
  fmt::print("output:    {}\n", o.output);
  return kSuccess;
}

void addReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* c = app.add_subcommand(
      "report",
      "One self-contained HTML page (inline SVG, no network) of a solution and its verification: "
      "summary, activations and excitations, tendon forces, actuator controls, replay errors");
  c->add_option("solution,--solution", o->solution, "Solution table (.sto) of inverse or solve")
      ->required();
  c->add_option("--outputs", o->outputs,
                "Outputs table (.sto) of musco inverse --outputs: fiber lengths, net generalized "
                "forces against the actuators, force-balance residuals");
  c->add_option("--verify", o->verify, "Verification report (.json) of musco verify");
  c->add_option("--output", o->output, "The HTML page to write (written whole)")->required();
  c->callback([o] { setExitCode(runReport(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(80, addReportCommand);

}  // namespace musco::cli

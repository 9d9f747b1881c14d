// `musco report SOLUTION [--outputs OUTPUTS.sto] [--verify REPORT.json] [--emg EMG.sto
// [--emg-map CHANNEL=MUSCLE,…]] --output report.html`:
// one self-contained HTML page of a solution (summary, activations and excitations, tendon
// forces, actuator controls), its derived outputs (fiber lengths, net generalized forces and
// who supplies them, residuals) and its verification report (report/html_report.hpp).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>

#include "cli/command_registry.hpp"
#include "cli/html_report_file.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/table_reader.hpp"

namespace musco::cli {
namespace {

struct ReportOptions {
  std::string solution, outputs, verify, output, emg, emgMap, png;
};

int runReport(const ReportOptions& o) {
  checkOutputPath(o.output);
  const Table solution = readTable(o.solution);
  std::optional<Table> outputs;
  if (!o.outputs.empty()) outputs = readTable(o.outputs);
  std::optional<Table> emg;
  if (!o.emg.empty()) emg = readTable(o.emg);
  if (!o.emgMap.empty() && !emg) throw InputError("--emg-map needs --emg EMG.sto");
  ReportSources sources;
  sources.outputs = outputs ? &*outputs : nullptr;
  sources.verifyPath = o.verify;
  sources.emg = emg ? &*emg : nullptr;
  sources.emgMap = o.emgMap;
  sources.pngDir = o.png;
  const int figures = writeHtmlReport(o.output, solution, sources);
  fmt::print("report of {} ({} rows): {} figures{}\n", o.solution, solution.numRows(), figures,
             o.verify.empty() ? "" : ", verification " + o.verify);
  if (!o.png.empty()) fmt::print("png:       {} ({} files)\n", o.png, figures);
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
  c->add_option("--emg", o->emg,
                "EMG table (.sto/.mot): each channel named as a muscle (or paired by --emg-map) "
                "drawn over its activation, scaled to the activation's peak");
  c->add_option("--emg-map", o->emgMap,
                "CHANNEL=MUSCLE,…: which muscle each EMG channel goes with (e.g. "
                "soleus=soleus_r,gastrocnemius=gasmed_r)");
  c->add_option("--png", o->png,
                "Folder (created if missing) for every figure as a PNG too, <section>_<name>.png, "
                "drawn by rsvg-convert (librsvg2-bin)");
  c->add_option("--output", o->output, "The HTML page to write (written whole)")->required();
  c->callback([o] { setExitCode(runReport(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(80, addReportCommand);

}  // namespace musco::cli

#pragma once
// Writes the HTML page of `musco report` (report/html_report.hpp), and optionally each of its
// figures as a PNG (png_export.hpp): shared by `musco report` and `musco inverse --report`.
// Written whole or not at all.
#include <string>
#include <vector>

#include "io/table.hpp"
#include "nlp/solve_result.hpp"

namespace musco::cli {

/// What a report is drawn from besides the solution; every member may be empty or null.
struct ReportSources {
  const Table* outputs = nullptr;  ///< `inverse --outputs`: fiber lengths, moments, residuals
  std::string verifyPath;          ///< a verification report (.json)
  const Table* emg = nullptr;      ///< EMG over the activations (report/emg_overlay.hpp) …
  std::string emgMap;              ///< … paired by this `CHANNEL=MUSCLE,…` map
  const std::vector<IterationRecord>* history = nullptr;  ///< Ipopt's convergence
  std::string pngDir;  ///< also every figure as a PNG in this folder
  /// The run's options as a setup file (setup_writer.hpp) or problem file, for the summary.
  std::string runOptions;
};

/// `--report PATH` of a solving command (inverse, track, solve), written whatever the verdict
/// (a failed solve is worth a look): the page of `solution` with Ipopt's convergence from
/// `result`, its `outputs` (may be null), the verification at `verifyPath` only when the solve
/// succeeded (a failed one is not verified) and the run's options. Prints `report: PATH`.
void writeSolveReport(const std::string& path, const Table& solution, const SolveResult& result,
                      const Table* outputs, const std::string& verifyPath,
                      const std::string& runOptions);

/// Returns the number of figures. Throws InputError naming the file on a bad verification
/// report or a table without the columns a report draws.
int writeHtmlReport(const std::string& path, const Table& solution, const ReportSources& sources);

}  // namespace musco::cli

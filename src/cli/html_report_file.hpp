#pragma once
// Writes the HTML page of `musco report` (report/html_report.hpp) for a solution table, its
// outputs table (may be null) and a verification report file (may be empty): shared by
// `musco report` and `musco inverse --report`. Written whole or not at all.
#include <string>

#include "io/table.hpp"
#include "nlp/solve_result.hpp"

namespace musco::cli {

/// Returns the number of figures. Throws InputError naming the file on a bad verification
/// report or a table without the columns a report draws.
/// `emg` (may be null) is overlaid on the activations as report/emg_overlay.hpp pairs them with
/// `emgMap`; `history` (may be null) adds Ipopt's convergence (report/convergence_figures.hpp).
int writeHtmlReport(const std::string& path, const Table& solution, const Table* outputs,
                    const std::string& verifyPath, const Table* emg = nullptr,
                    const std::string& emgMap = "",
                    const std::vector<IterationRecord>* history = nullptr);

}  // namespace musco::cli

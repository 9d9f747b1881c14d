#pragma once
// `musco report`: one self-contained HTML page (no script, no network, no external file: it
// opens from a USB stick) of a solution and, optionally, its verification report:
//   1. summary: the file, its time range and rows, and every header line (solver status,
//      iterations, objective and its terms, solver time);
//   2. figures (solution_figures.hpp: of the solution and, when given, of its outputs table),
//      each an inline <svg> inside a <figure class="plot">, muscles and coordinates of a
//      right/left pair side by side in a two-column grid;
//   3. with a verification report (`musco verify --output`): its verdict and failures, the
//      replay errors (overall and per muscle, CVODES and IDAS), the joint-moment errors against
//      the net moments, and the forward simulation's drift per state, as tables.
#include <string>
#include <vector>

#include "io/table.hpp"
#include "report/solution_figures.hpp"

namespace musco {

/// `verifyJson` empty: no verification section. Throws InputError naming `verifyPath` when the
/// text is not a JSON object. `runOptions` (may be empty): the run's every option as a setup or
/// problem file, shown verbatim in the summary (a solution file does not record them).
std::string renderHtmlReport(const Table& solution, const std::vector<ReportFigure>& figures,
                             const std::string& verifyPath, const std::string& verifyJson,
                             const std::string& runOptions = "");

}  // namespace musco

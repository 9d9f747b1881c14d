// `musco compare SOLUTION REFERENCE`: a regression check of a solution (or an `id`, `geometry`
// or `static-optimization` table, or a Moco solution) against a reference, by Moco's RMS
// criterion (compare/table_comparison.hpp), with the worst columns and a verdict: exit 1 when a
// tolerance is exceeded, 2 on bad input (naming the file and column).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "cli/command_registry.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "compare/column_groups.hpp"
#include "compare/comparison_report.hpp"
#include "compare/table_comparison.hpp"
#include "io/atomic_file.hpp"
#include "io/table_reader.hpp"
#include "signal/trajectory_rms.hpp"

namespace musco::cli {
namespace {

struct CompareOptions {
  std::string solution, reference, report;
  ColumnPatterns patterns;
  CompareTolerances tolerances;
  int worst = 10;
};

void checkTolerance(const std::optional<double>& t, const char* option) {
  if (t && !(*t >= 0 && std::isfinite(*t)))
    throw InputError(fmt::format("{} {}: expected a finite number ≥ 0", option, *t));
}

/// Moco's criterion counts a table as 0 outside its own range: say so when the ranges differ.
void warnAboutTimeRanges(const TableComparison& c) {
  const double slack = kTimeRangeSlack * (std::max(c.solutionEnd, c.referenceEnd) -
                                          std::min(c.solutionStart, c.referenceStart));
  if (std::abs(c.solutionStart - c.referenceStart) > slack ||
      std::abs(c.solutionEnd - c.referenceEnd) > slack)
    warning(
        "the time ranges differ (solution {:.6g}–{:.6g} s, reference {:.6g}–{:.6g} s): "
        "Moco's criterion counts each table as 0 outside its own range",
        c.solutionStart, c.solutionEnd, c.referenceStart, c.referenceEnd);
}

int runCompare(const CompareOptions& o) {
  checkTolerance(o.tolerances.rms, "--rms-tolerance");
  checkTolerance(o.tolerances.max, "--max-tolerance");
  if (o.worst < 0) throw InputError(fmt::format("--worst {}: expected an integer ≥ 0", o.worst));
  if (!o.report.empty()) checkOutputPath(o.report);
  const Table solution = readTable(o.solution);
  const Table reference = readTable(o.reference);
  const std::vector<ColumnGroup> groups = selectColumnGroups(reference, o.patterns);
  const TableComparison c = compareTables(solution, reference, groups);
  warnAboutTimeRanges(c);
  const CompareVerdict verdict = judgeComparison(c, o.tolerances);
  if (!o.report.empty())
    writeFileAtomically(o.report, formatComparisonJson(c, o.tolerances, verdict));
  fmt::print("{}", formatComparisonSummary(c, o.tolerances, verdict, o.worst));
  if (!o.report.empty()) fmt::print("report:    {}\n", o.report);
  return verdict.pass ? kSuccess : kFailed;
}

void addCompareCommand(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* c = app.add_subcommand(
      "compare",
      "Compare a solution or table with a reference by Moco's RMS criterion (columns matched by "
      "name, time grids interpolated); exit 1 when a tolerance is exceeded");
  c->add_option("solution,--solution", o->solution, "The table to check (.sto/.mot)")->required();
  c->add_option("reference,--reference", o->reference, "The reference table (.sto/.mot)")
      ->required();
  c->add_option("--states", o->patterns.states,
                "Regular expression over the whole label choosing the reference's states "
                "(solution files; default all; 'none' skips them)");
  c->add_option("--controls", o->patterns.controls,
                "Regular expression choosing the reference's controls (solution files; default "
                "all; 'none' skips them)");
  c->add_option("--columns", o->patterns.columns,
                "Regular expression choosing any of the reference's columns, compared as one "
                "group (instead of --states/--controls)");
  c->add_option("--rms-tolerance", o->tolerances.rms,
                "Fail (exit 1) when a group's RMS exceeds this (the columns' units; Moco's "
                "regression tests use 1e-2); default: not judged");
  c->add_option("--max-tolerance", o->tolerances.max,
                "Fail (exit 1) when a column's largest difference exceeds this; default: not "
                "judged");
  c->add_option("--worst", o->worst, "How many of the worst columns to list")->default_val(10);
  c->add_option("--report", o->report, "JSON report of every group and column (written whole)");
  c->callback([o] { setExitCode(runCompare(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(75, addCompareCommand);

}  // namespace musco::cli

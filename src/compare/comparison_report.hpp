#pragma once
// The verdict of a comparison (table_comparison.hpp) against tolerances, and its two forms: the
// terminal summary (each group's RMS and max, then the worst columns by RMS) and the JSON report
//   {"solution", "reference", "criterion", "time": {"solution": [t0, t1], "reference": [t0, t1],
//    "solution_rows", "reference_rows"}, "tolerances": {"rms", "max"} (null: not judged),
//    "pass", "failures": [...], "groups": {<name>: {"pattern", "columns", "rms", "max",
//    "worst_column"}}, "columns": {<label>: {"group", "rms", "max", "max_time"}},
//    "solution_columns_not_compared"}.
// Verdict: pass when every group's RMS is ≤ the RMS tolerance and every column's max is ≤ the
// max tolerance (a tolerance not given is not judged).
#include <optional>
#include <string>
#include <vector>

#include "compare/table_comparison.hpp"

namespace musco {

struct CompareTolerances {
  std::optional<double> rms, max;
};

struct CompareVerdict {
  bool pass = true;
  std::vector<std::string> failures;  ///< one line each: the group or column and its figure
};

CompareVerdict judgeComparison(const TableComparison& c, const CompareTolerances& tolerances);

std::string formatComparisonJson(const TableComparison& c, const CompareTolerances& tolerances,
                                 const CompareVerdict& verdict);

/// `worst`: how many columns the table of worst columns lists.
std::string formatComparisonSummary(const TableComparison& c, const CompareTolerances& tolerances,
                                    const CompareVerdict& verdict, int worst);

}  // namespace musco

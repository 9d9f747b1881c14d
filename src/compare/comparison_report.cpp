#include "compare/comparison_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace musco {
namespace {

using Json = nlohmann::ordered_json;

Json optionalJson(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

}  // namespace

CompareVerdict judgeComparison(const TableComparison& c, const CompareTolerances& tolerances) {
  CompareVerdict v;
  if (tolerances.rms)
    for (const GroupDifference& g : c.groups)
      if (!(g.rms <= *tolerances.rms))
        v.failures.push_back(fmt::format("{}: RMS {:.3e} > {:g} (--rms-tolerance; worst column {})",
                                         g.group.name, g.rms, *tolerances.rms, g.worst));
  if (tolerances.max)
    for (const ColumnDifference& col : c.columns)
      if (!(col.max <= *tolerances.max))
        v.failures.push_back(
            fmt::format("{}: max |difference| {:.3e} at t = {:.6g} s > {:g} "
                        "(--max-tolerance)",
                        col.label, col.max, col.maxTime, *tolerances.max));
  v.pass = v.failures.empty();
  return v;
}

std::string formatComparisonJson(const TableComparison& c, const CompareTolerances& tolerances,
                                 const CompareVerdict& verdict) {
  Json groups = Json::object();
  for (const GroupDifference& g : c.groups)
    groups[g.group.name] = Json{{"pattern", g.group.pattern ? Json(*g.group.pattern) : Json()},
                                {"columns", g.group.labels.size()},
                                {"rms", g.rms},
                                {"max", g.max},
                                {"worst_column", g.worst}};
  Json columns = Json::object();
  for (const ColumnDifference& col : c.columns)
    columns[col.label] =
        Json{{"group", col.group}, {"rms", col.rms}, {"max", col.max}, {"max_time", col.maxTime}};
  const Json report{
      {"solution", c.solutionFile},
      {"reference", c.referenceFile},
      {"criterion",
       "Moco's compareContinuousVariablesRMS: sqrt(integral of the summed squared differences / "
       "(duration x columns)) per group"},
      {"time", Json{{"solution", Json::array({c.solutionStart, c.solutionEnd})},
                    {"reference", Json::array({c.referenceStart, c.referenceEnd})},
                    {"solution_rows", c.solutionRows},
                    {"reference_rows", c.referenceRows}}},
      {"tolerances",
       Json{{"rms", optionalJson(tolerances.rms)}, {"max", optionalJson(tolerances.max)}}},
      {"pass", verdict.pass},
      {"failures", verdict.failures},
      {"groups", groups},
      {"columns", columns},
      {"solution_columns_not_compared", c.solutionOnlyColumns}};
  return report.dump(2) + "\n";
}

std::string formatComparisonSummary(const TableComparison& c, const CompareTolerances& tolerances,
                                    const CompareVerdict& verdict, int worst) {
  std::string s = fmt::format("compare {}\n   with {} (Moco's RMS criterion)\n", c.solutionFile,
                              c.referenceFile);
  s += fmt::format(
      "time:      solution {:.6g}–{:.6g} s ({} rows), reference {:.6g}–{:.6g} s ({} "
      "rows)\n",
      c.solutionStart, c.solutionEnd, c.solutionRows, c.referenceStart, c.referenceEnd,
      c.referenceRows);
  s += fmt::format("{:<10} {:>7} {:>11} {:>11}  {}\n", "group", "columns", "RMS", "max",
                   "worst column");
  for (const GroupDifference& g : c.groups)
    s += fmt::format("{:<10} {:>7} {:>11.4e} {:>11.4e}  {}\n", g.group.name, g.group.labels.size(),
                     g.rms, g.max, g.worst);
  std::vector<const ColumnDifference*> order;
  for (const ColumnDifference& col : c.columns) order.push_back(&col);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto* a, const auto* b) { return a->rms > b->rms; });
  const size_t n = std::min(order.size(), static_cast<size_t>(std::max(worst, 0)));
  if (n > 0) {
    s += fmt::format("worst columns by RMS ({} of {}):\n", n, order.size());
    s += fmt::format("  {:<56} {:<9} {:>11} {:>11} {:>10}\n", "column", "group", "RMS", "max",
                     "at t (s)");
    for (size_t i = 0; i < n; ++i)
      s += fmt::format("  {:<56} {:<9} {:>11.4e} {:>11.4e} {:>10.6g}\n", order[i]->label,
                       order[i]->group, order[i]->rms, order[i]->max, order[i]->maxTime);
  }
  if (c.solutionOnlyColumns > 0)
    s += fmt::format("not compared: {} column(s) of the solution\n", c.solutionOnlyColumns);
  if (!tolerances.rms && !tolerances.max)
    s += "verdict:   not judged (no --rms-tolerance or --max-tolerance)\n";
  else if (verdict.pass)
    s += fmt::format(
        "verdict:   pass ({}{}{})\n",
        tolerances.rms ? fmt::format("every group's RMS ≤ {:g}", *tolerances.rms) : "",
        tolerances.rms && tolerances.max ? ", " : "",
        tolerances.max ? fmt::format("every column's max ≤ {:g}", *tolerances.max) : "");
  else {
    s += fmt::format("verdict:   FAIL ({} failure(s))\n", verdict.failures.size());
    const size_t shown = std::min<size_t>(verdict.failures.size(), 20);
    for (size_t i = 0; i < shown; ++i) s += "  " + verdict.failures[i] + "\n";
    if (shown < verdict.failures.size())
      s += fmt::format("  … and {} more (all in the --report file)\n",
                       verdict.failures.size() - shown);
  }
  return s;
}

}  // namespace musco

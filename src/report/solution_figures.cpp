#include "report/solution_figures.hpp"

#include <algorithm>
#include <map>

#include "common/error.hpp"

namespace musco {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<double> columnOf(const Table& t, Eigen::Index j) {
  return std::vector<double>(t.data.col(j).data(), t.data.col(j).data() + t.numRows());
}

/// `soleus_r` → (`soleus`, 0), `soleus_l` → (`soleus`, 1), `torso` → (`torso`, 2).
std::pair<std::string, int> sideOf(const std::string& muscle) {
  if (endsWith(muscle, "_r")) return {muscle.substr(0, muscle.size() - 2), 0};
  if (endsWith(muscle, "_l")) return {muscle.substr(0, muscle.size() - 2), 1};
  return {muscle, 2};
}

}  // namespace

std::vector<ReportFigure> makeSolutionFigures(const Table& solution) {
  const std::string prefix = "/forceset/";
  std::vector<std::string> muscles, actuators;
  for (const std::string& label : solution.labels) {
    if (label.rfind(prefix, 0) != 0) continue;
    const std::string rest = label.substr(prefix.size());
    if (endsWith(rest, "/activation")) muscles.push_back(rest.substr(0, rest.size() - 11));
  }
  for (const std::string& label : solution.labels) {
    if (label.rfind(prefix, 0) != 0) continue;
    const std::string rest = label.substr(prefix.size());
    if (rest.find('/') == std::string::npos && rest.find('|') == std::string::npos &&
        std::find(muscles.begin(), muscles.end(), rest) == muscles.end())
      actuators.push_back(rest);
  }
  if (muscles.empty() && actuators.empty())
    throw InputError(solution.sourceFile, 0,
                     "no /forceset/<muscle>/activation or /forceset/<actuator> column: not a "
                     "solution of musco inverse, musco solve or Moco");

  // Pairs in order of first appearance, right before left.
  std::map<std::string, size_t> firstSeen;
  for (size_t i = 0; i < muscles.size(); ++i) firstSeen.emplace(sideOf(muscles[i]).first, i);
  std::stable_sort(muscles.begin(), muscles.end(), [&](const auto& a, const auto& b) {
    const auto sa = sideOf(a), sb = sideOf(b);
    const size_t fa = firstSeen[sa.first], fb = firstSeen[sb.first];
    return fa != fb ? fa < fb : sa.second < sb.second;
  });

  std::vector<ReportFigure> figures;
  const std::vector<double>& t = solution.time;
  for (const std::string& m : muscles) {
    PlotFigure f{m, "time (s)", "activation, excitation (–)", {}};
    f.series.push_back({"activation", t,
                        columnOf(solution, solution.columnIndex(prefix + m + "/activation")),
                        PlotSeries::Style::Line, "#1f77b4", false});
    if (const auto e = solution.findColumn(prefix + m))
      f.series.push_back(
          {"excitation", t, columnOf(solution, *e), PlotSeries::Style::Line, "#d62728", true});
    figures.push_back({"activations", sideOf(m).first, std::move(f)});
  }
  for (const std::string& m : muscles)
    if (const auto c = solution.findColumn(prefix + m + "/normalized_tendon_force")) {
      PlotFigure f{m, "time (s)", "tendon force / max isometric force (–)", {}};
      f.series.push_back({"normalized tendon force", t, columnOf(solution, *c),
                          PlotSeries::Style::Line, "#2ca02c", false});
      figures.push_back({"tendon-forces", sideOf(m).first, std::move(f)});
    }
  if (!actuators.empty()) {
    PlotFigure f{
        "actuator controls (force = control × optimal force)", "time (s)", "control (–)", {}};
    for (size_t i = 0; i < actuators.size(); ++i) {
      PlotSeries s{actuators[i],
                   t,
                   columnOf(solution, solution.columnIndex(prefix + actuators[i])),
                   PlotSeries::Style::Line,
                   "",
                   (i + i / 10) % 2 == 1};
      f.series.push_back(std::move(s));
    }
    figures.push_back({"actuators", "", std::move(f)});
  }
  return figures;
}

}  // namespace musco

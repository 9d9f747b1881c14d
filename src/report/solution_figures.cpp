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

/// Pairs in order of first appearance, right before left.
void orderInPairs(std::vector<std::string>& names) {
  std::map<std::string, size_t> firstSeen;
  for (size_t i = 0; i < names.size(); ++i) firstSeen.emplace(sideOf(names[i]).first, i);
  std::stable_sort(names.begin(), names.end(), [&](const auto& a, const auto& b) {
    const auto sa = sideOf(a), sb = sideOf(b);
    const size_t fa = firstSeen[sa.first], fb = firstSeen[sb.first];
    return fa != fb ? fa < fb : sa.second < sb.second;
  });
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

  orderInPairs(muscles);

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
  std::vector<std::string> values;
  for (const std::string& label : solution.labels)
    if (label.rfind("/jointset/", 0) == 0 && endsWith(label, "/value")) values.push_back(label);
  if (!values.empty()) {
    PlotFigure f{"coordinate values", "time (s)", "value (rad or m)", {}};
    for (size_t i = 0; i < values.size(); ++i) {
      // /jointset/<joint>/<coordinate>/value → <coordinate>
      const std::string path = values[i].substr(0, values[i].size() - 6);
      f.series.push_back({path.substr(path.rfind('/') + 1), t,
                          columnOf(solution, solution.columnIndex(values[i])),
                          PlotSeries::Style::Line, "", (i + i / 10) % 2 == 1});
    }
    figures.push_back({"coordinates", "", std::move(f)});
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

std::vector<ReportFigure> makeOutputsFigures(const Table& outputs) {
  const std::string prefix = "/forceset/";
  std::vector<std::string> muscles, coordinates, actuators, tracked;
  for (const std::string& label : outputs.labels) {
    const size_t bar = label.find('|');
    if (bar == std::string::npos) continue;
    const std::string owner = label.substr(0, bar), quantity = label.substr(bar + 1);
    if (quantity == "normalized_fiber_length" && owner.rfind(prefix, 0) == 0)
      muscles.push_back(owner.substr(prefix.size()));
    else if (quantity == "net_generalized_force")
      coordinates.push_back(owner);
    else if (quantity == "actuation" && owner.rfind(prefix, 0) == 0)
      actuators.push_back(owner.substr(prefix.size()));
    else if (quantity == "tracking_error")
      tracked.push_back(owner);
  }
  if (muscles.empty() && coordinates.empty() && tracked.empty())
    throw InputError(outputs.sourceFile, 0,
                     "no /forceset/<muscle>|normalized_fiber_length, "
                     "<coordinate>|net_generalized_force or <coordinate>|tracking_error column: "
                     "not a table of musco inverse or musco track --outputs");
  orderInPairs(muscles);
  std::vector<std::string> ordered = coordinates;
  orderInPairs(ordered);
  std::vector<ReportFigure> figures;
  const std::vector<double>& t = outputs.time;
  for (const std::string& m : muscles) {
    PlotFigure f{m, "time (s)", "fiber length / optimal fiber length (–)", {}};
    f.series.push_back(
        {"normalized fiber length", t,
         columnOf(outputs, outputs.columnIndex(prefix + m + "|normalized_fiber_length")),
         PlotSeries::Style::Line, "#9467bd", false});
    figures.push_back({"fiber-lengths", sideOf(m).first, std::move(f)});
  }
  PlotFigure residuals{
      "force-balance residual per coordinate", "time (s)", "residual (N·m or N)", {}};
  for (size_t k = 0; k < ordered.size(); ++k) {
    const std::string& q = ordered[k];
    const Eigen::VectorXd net = outputs.column(q + "|net_generalized_force");
    Eigen::VectorXd muscles = net;
    PlotFigure f{q, "time (s)", "generalized force (N·m or N)", {}};
    f.series.push_back({"net (muscles + actuators)", t,
                        std::vector<double>(net.data(), net.data() + net.size()),
                        PlotSeries::Style::Line, "#000000", false});
    for (const std::string& a : actuators)
      if (a == q || endsWith(a, "_" + q)) {
        const Eigen::VectorXd v = outputs.column(prefix + a + "|actuation");
        muscles -= v;
        f.series.push_back({a, t, std::vector<double>(v.data(), v.data() + v.size()),
                            PlotSeries::Style::Line, "#d62728", true});
      }
    if (const auto r = outputs.findColumn(q + "|force_balance_residual")) {
      muscles -= outputs.data.col(*r);
      residuals.series.push_back(
          {q, t, columnOf(outputs, *r), PlotSeries::Style::Line, "", (k + k / 10) % 2 == 1});
    }
    f.series.push_back({"muscles", t,
                        std::vector<double>(muscles.data(), muscles.data() + muscles.size()),
                        PlotSeries::Style::Line, "#1f77b4", false});
    figures.push_back({"moments", sideOf(q).first, std::move(f)});
  }
  if (!residuals.series.empty()) figures.push_back({"residuals", "", std::move(residuals)});
  // A track table has no net forces to share out: its actuators' forces get a figure of their
  // own, and its tracking errors another.
  // Each series is named by its owner's last path element (actuator, coordinate name), its
  // column is prefix + owner + quantity.
  const auto lines = [&](PlotFigure f, const std::vector<std::string>& owners,
                         const std::string& ownerPrefix, const std::string& quantity) {
    for (size_t i = 0; i < owners.size(); ++i)
      f.series.push_back(
          {owners[i].substr(owners[i].rfind('/') + 1), t,
           columnOf(outputs, outputs.columnIndex(ownerPrefix + owners[i] + quantity)),
           PlotSeries::Style::Line, "", (i + i / 10) % 2 == 1});
    return f;
  };
  if (coordinates.empty() && !actuators.empty())
    figures.push_back({"actuator-forces", "",
                       lines({"actuator forces", "time (s)", "force (N·m or N)", {}}, actuators,
                             prefix, "|actuation")});
  if (!tracked.empty())
    figures.push_back(
        {"tracking-errors", "",
         lines({"q − q_ref per coordinate", "time (s)", "tracking error (rad or m)", {}}, tracked,
               "", "|tracking_error")});
  return figures;
}

}  // namespace musco

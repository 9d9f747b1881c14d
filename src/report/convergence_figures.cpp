#include "report/convergence_figures.hpp"

#include <cmath>

namespace musco {

std::vector<ReportFigure> makeConvergenceFigures(const std::vector<IterationRecord>& history) {
  if (history.empty()) return {};
  std::vector<double> k, objective, primal, dual, mu;
  for (const IterationRecord& r : history) {
    k.push_back(r.iteration);
    objective.push_back(r.objective);
    primal.push_back(std::log10(r.primalInfeasibility));  // −inf at 0: skipped by the plot
    dual.push_back(std::log10(r.dualInfeasibility));
    mu.push_back(std::log10(r.mu));
  }
  PlotFigure f{"Ipopt: objective", "iteration", "objective", {}};
  f.series.push_back({"objective", k, objective, PlotSeries::Style::Line, "#000000", false});
  PlotFigure g{
      "Ipopt: infeasibilities and barrier parameter", "iteration", "log10 of the value", {}};
  g.series.push_back(
      {"primal infeasibility", k, primal, PlotSeries::Style::Line, "#d62728", false});
  g.series.push_back({"dual infeasibility", k, dual, PlotSeries::Style::Line, "#1f77b4", true});
  g.series.push_back({"barrier parameter mu", k, mu, PlotSeries::Style::Markers, "#555555", false});
  return {{"convergence", "ipopt", std::move(f)}, {"convergence", "ipopt", std::move(g)}};
}

}  // namespace musco

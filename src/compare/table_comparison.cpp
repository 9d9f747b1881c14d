#include "compare/table_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "common/error.hpp"
#include "signal/spline.hpp"
#include "signal/trajectory_rms.hpp"

namespace musco {
namespace {

/// The named columns of t as a trajectory (each checked finite).
SampledTrajectory sample(const Table& t, const std::vector<std::string>& labels) {
  SampledTrajectory s{
      t.time, Eigen::MatrixXd(t.numRows(), static_cast<Eigen::Index>(labels.size())), t.sourceFile};
  for (size_t c = 0; c < labels.size(); ++c) {
    const Eigen::Index j = t.columnIndex(labels[c]);
    for (Eigen::Index i = 0; i < t.numRows(); ++i)
      if (!std::isfinite(t.data(i, j)))
        throw InputError(t.sourceFile, "column '" + labels[c] + "'",
                         "not finite at t = " + std::to_string(t.time[i]) + " s");
    s.values.col(static_cast<Eigen::Index>(c)) = t.data.col(j);
  }
  return s;
}

void checkTables(const Table& solution, const Table& reference) {
  for (const Table* t : {&solution, &reference})
    if (t->numRows() < 2)
      throw InputError(t->sourceFile, 0, "a table needs at least 2 rows to be compared");
  if (solution.inDegrees != reference.inDegrees)
    throw InputError(solution.sourceFile, 0,
                     std::string("inDegrees=") + (solution.inDegrees ? "yes" : "no") +
                         " but the reference " + reference.sourceFile +
                         " has inDegrees=" + (reference.inDegrees ? "yes" : "no") +
                         ": compare tables in the same units");
  if (solution.time.back() < reference.time.front() ||
      reference.time.back() < solution.time.front())
    throw InputError(
        solution.sourceFile, 0,
        "its time range does not overlap the reference's (" + reference.sourceFile + ")");
}

/// Per column: the largest |y − ŷ| over both tables' rows inside the overlap, and where.
void calcMaxima(const SampledTrajectory& a, const SampledTrajectory& b,
                std::vector<ColumnDifference>& out) {
  const SplineSet sa(interpolatingDegree(5, static_cast<int>(a.time.size())), a.time, a.values,
                     a.what);
  const SplineSet sb(interpolatingDegree(5, static_cast<int>(b.time.size())), b.time, b.values,
                     b.what);
  const double lo = std::max(a.time.front(), b.time.front());
  const double hi = std::min(a.time.back(), b.time.back());
  // As the RMS does (trajectory_rms.hpp), ends that differ by printing precision still match.
  const double slack = kTimeRangeSlack * (std::max(a.time.back(), b.time.back()) -
                                          std::min(a.time.front(), b.time.front()));
  std::vector<double> times;
  for (const std::vector<double>* grid : {&a.time, &b.time})
    for (double t : *grid)
      if (lo - slack <= t && t <= hi + slack) times.push_back(std::clamp(t, lo, hi));
  const Eigen::Index C = a.values.cols();
  Eigen::VectorXd ya(C), yb(C);
  for (ColumnDifference& column : out) column.maxTime = times.front();  // lo itself is a row
  for (double t : times) {
    sa.calcDerivatives(0, std::clamp(t, a.time.front(), a.time.back()), ya);
    sb.calcDerivatives(0, std::clamp(t, b.time.front(), b.time.back()), yb);
    for (Eigen::Index c = 0; c < C; ++c) {
      const double d = std::abs(ya[c] - yb[c]);
      ColumnDifference& column = out[static_cast<size_t>(c)];
      if (d > column.max) {
        column.max = d;
        column.maxTime = t;
      }
    }
  }
}

}  // namespace

TableComparison compareTables(const Table& solution, const Table& reference,
                              const std::vector<ColumnGroup>& groups) {
  checkTables(solution, reference);
  TableComparison r;
  r.solutionFile = solution.sourceFile;
  r.referenceFile = reference.sourceFile;
  r.solutionStart = solution.time.front();
  r.solutionEnd = solution.time.back();
  r.referenceStart = reference.time.front();
  r.referenceEnd = reference.time.back();
  r.solutionRows = static_cast<int>(solution.numRows());
  r.referenceRows = static_cast<int>(reference.numRows());

  std::set<std::string> compared;
  for (const ColumnGroup& g : groups) {
    for (const std::string& label : g.labels)
      if (!solution.findColumn(label))
        throw InputError(
            solution.sourceFile, "column '" + label + "'",
            "missing; the reference " + reference.sourceFile + " has it (" + g.name + ")");
    const SampledTrajectory a = sample(solution, g.labels), b = sample(reference, g.labels);
    GroupDifference group{g, calcMocoTrajectoryRms(a, b), 0.0, ""};
    std::vector<ColumnDifference> columns(g.labels.size());
    calcMaxima(a, b, columns);
    double worstRms = -1.0;
    for (size_t c = 0; c < g.labels.size(); ++c) {
      const auto j = static_cast<Eigen::Index>(c);
      SampledTrajectory ac{a.time, a.values.col(j), a.what}, bc{b.time, b.values.col(j), b.what};
      columns[c].label = g.labels[c];
      columns[c].group = g.name;
      columns[c].rms = calcMocoTrajectoryRms(ac, bc);
      group.max = std::max(group.max, columns[c].max);
      if (columns[c].rms > worstRms) {
        worstRms = columns[c].rms;
        group.worst = g.labels[c];
      }
      compared.insert(g.labels[c]);
    }
    r.groups.push_back(std::move(group));
    r.columns.insert(r.columns.end(), columns.begin(), columns.end());
  }
  for (const std::string& label : solution.labels)
    if (!compared.count(label)) ++r.solutionOnlyColumns;
  return r;
}

}  // namespace musco

#pragma once
// Every index of the transcribed NLP (FATROP's ProblemDims, architecture.md habit 5): the only
// place offsets are computed.
//   Variables, grouped by grid point k = 0..G−1 (G = nP + 1), n_z = n_x + n_u + n_v each:
//     index(kind, k, j) = k·n_z + offset(kind) + j,  offset = 0 | n_x | n_x + n_u
//   Constraints, in grid order so the KKT matrix stays banded:
//     for k = 0..G−1:
//       every path constraint c enforced at k (mesh points; midpoints if c.atMidpoints)
//       if k = iP (end of interval i ≥ 1): for each interval stencil s of the scheme, one row
//         per component of its kind (defects: one per state; control interpolation: per
//         control)
//     then every endpoint constraint e.
#include <iosfwd>
#include <string>
#include <vector>

#include "ocp/ocp_problem.hpp"

namespace musco {

/// What an interval stencil constrains (its name and the kind whose components it spans).
struct StencilInfo {
  std::string name;
  VariableKind kind = VariableKind::State;
};

class NlpLayout {
 public:
  NlpLayout(const OcpProblem& problem, int numIntervals, int pointsPerInterval,
            std::vector<StencilInfo> stencils);

  int numVariables() const { return numGrid_ * nz_; }
  int numConstraints() const { return numConstraints_; }
  int numGridPoints() const { return numGrid_; }
  int numIntervals() const { return numIntervals_; }
  int pointsPerInterval() const { return pointsPerInterval_; }
  int numPointVariables() const { return nz_; }
  int numOf(VariableKind kind) const { return count_[static_cast<int>(kind)]; }
  int numStencils() const { return static_cast<int>(stencils_.size()); }
  const StencilInfo& getStencil(int s) const { return stencils_[s]; }

  /// Grid point of local point p (0..P) of interval i (1..n): (i−1)P + p.
  int gridOfInterval(int interval, int p) const { return (interval - 1) * pointsPerInterval_ + p; }
  int gridOfMesh(int meshPoint) const { return meshPoint * pointsPerInterval_; }
  bool isMidpoint(int k) const { return k % pointsPerInterval_ != 0; }

  int pointOffset(int k) const { return k * nz_; }
  int variable(VariableKind kind, int k, int j) const {
    return k * nz_ + offset_[static_cast<int>(kind)] + j;
  }
  /// First row of path constraint c at grid k, or −1 when c is not enforced there.
  int pathRow(int c, int k) const { return pathRow_[static_cast<size_t>(k) * numPath_ + c]; }
  /// First row of stencil s in interval i (1..n); component j is row + j.
  int stencilRow(int interval, int s) const {
    return stencilRow_[static_cast<size_t>(interval - 1) * stencils_.size() + s];
  }
  int endpointRow(int e) const { return endpointRow_[e]; }

  /// "state 'x' @ grid 3 (t = 0.3)" style descriptions, for messages and debugging.
  std::string variableName(int index) const;
  std::string constraintName(int row) const;

  /// Where a constraint row comes from: `what` names it without its place ("path 'balance'
  /// row 2" or with the function's output name "path 'tendon equilibrium' tfl_r", "simpson
  /// defect of state 'a'", "endpoint 'x' row 0"); grid ≥ 0 for a path row,
  /// interval ≥ 1 for a stencil row, both −1 for an endpoint row.
  struct ConstraintRow {
    std::string what;
    int grid = -1, interval = -1;
  };
  ConstraintRow describeConstraintRow(int row) const;

  /// One line per grid point (at most maxGridPoints, then "..."), blocks with index ranges.
  void print(std::ostream& out, int maxGridPoints = 1000) const;

 private:
  int nz_;
  int count_[kNumVariableKinds];
  int offset_[kNumVariableKinds];
  int numIntervals_, pointsPerInterval_, numGrid_, numPath_;
  int numConstraints_ = 0;
  std::vector<StencilInfo> stencils_;
  std::vector<std::string> variableNames_[kNumVariableKinds];
  std::vector<std::string> pathNames_, endpointNames_;
  std::vector<std::vector<std::string>> pathOutputNames_;  ///< per path constraint, per row
  std::vector<int> pathSize_, endpointSize_;
  std::vector<int> pathRow_, stencilRow_, endpointRow_;
};

}  // namespace musco

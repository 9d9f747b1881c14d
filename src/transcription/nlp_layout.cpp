#include "transcription/nlp_layout.hpp"

#include <fmt/format.h>

#include <ostream>

#include "common/error.hpp"

namespace musco {

NlpLayout::NlpLayout(const OcpProblem& problem, int numIntervals, int pointsPerInterval,
                     std::vector<StencilInfo> stencils)
    : nz_(problem.numPointVariables()),
      numIntervals_(numIntervals),
      pointsPerInterval_(pointsPerInterval),
      numGrid_(numIntervals * pointsPerInterval + 1),
      numPath_(static_cast<int>(problem.getPathConstraints().size())),
      stencils_(std::move(stencils)) {
  MUSCO_ASSERT(numIntervals >= 1 && pointsPerInterval >= 1);
  for (int kind = 0; kind < kNumVariableKinds; ++kind) {
    count_[kind] = problem.numOf(static_cast<VariableKind>(kind));
    offset_[kind] = problem.offsetOf(static_cast<VariableKind>(kind));
    for (const VariableInfo& v : problem.getVariables(static_cast<VariableKind>(kind)))
      variableNames_[kind].push_back(v.name);
  }
  for (const PathConstraint& c : problem.getPathConstraints()) {
    pathNames_.push_back(c.function->getName());
    pathSize_.push_back(c.function->numOutputs());
    pathOutputNames_.emplace_back();
    for (int i = 0; i < c.function->numOutputs(); ++i)
      pathOutputNames_.back().push_back(c.function->getOutputName(i));
  }
  for (const EndpointConstraint& c : problem.getEndpointConstraints()) {
    endpointNames_.push_back(c.function->getName());
    endpointSize_.push_back(c.function->numOutputs());
  }

  pathRow_.assign(static_cast<size_t>(numGrid_) * numPath_, -1);
  stencilRow_.assign(static_cast<size_t>(numIntervals_) * stencils_.size(), -1);
  int row = 0;
  for (int k = 0; k < numGrid_; ++k) {
    for (int c = 0; c < numPath_; ++c) {
      if (isMidpoint(k) && !problem.getPathConstraints()[c].atMidpoints) continue;
      pathRow_[static_cast<size_t>(k) * numPath_ + c] = row;
      row += pathSize_[c];
    }
    if (k > 0 && !isMidpoint(k)) {
      const int interval = k / pointsPerInterval_;
      for (size_t s = 0; s < stencils_.size(); ++s) {
        stencilRow_[static_cast<size_t>(interval - 1) * stencils_.size() + s] = row;
        row += numOf(stencils_[s].kind);
      }
    }
  }
  for (int size : endpointSize_) {
    endpointRow_.push_back(row);
    row += size;
  }
  numConstraints_ = row;
}

std::string NlpLayout::variableName(int index) const {
  MUSCO_ASSERT(index >= 0 && index < numVariables());
  const int k = index / nz_;
  int local = index % nz_;
  int kind = 0;
  while (local >= count_[kind]) local -= count_[kind++];
  return fmt::format("{} '{}' @ grid {}{}", toString(static_cast<VariableKind>(kind)),
                     variableNames_[kind][local], k, isMidpoint(k) ? " (midpoint)" : "");
}

NlpLayout::ConstraintRow NlpLayout::describeConstraintRow(int row) const {
  MUSCO_ASSERT(row >= 0 && row < numConstraints_);
  for (int k = 0; k < numGrid_; ++k)
    for (int c = 0; c < numPath_; ++c) {
      const int r = pathRow(c, k);
      if (r >= 0 && row >= r && row < r + pathSize_[c])
        return {fmt::format("path '{}' {}", pathNames_[c], pathOutputNames_[c][row - r]), k, -1};
    }
  for (int i = 1; i <= numIntervals_; ++i)
    for (int s = 0; s < numStencils(); ++s) {
      const int r = stencilRow(i, s);
      const int kind = static_cast<int>(stencils_[s].kind);
      if (row >= r && row < r + count_[kind])
        return {fmt::format("{} of {} '{}'", stencils_[s].name, toString(stencils_[s].kind),
                            variableNames_[kind][row - r]),
                -1, i};
    }
  for (size_t e = 0; e < endpointRow_.size(); ++e)
    if (row >= endpointRow_[e] && row < endpointRow_[e] + endpointSize_[e])
      return {fmt::format("endpoint '{}' row {}", endpointNames_[e], row - endpointRow_[e]), -1,
              -1};
  return {"?", -1, -1};
}

std::string NlpLayout::constraintName(int row) const {
  const ConstraintRow where = describeConstraintRow(row);
  if (where.grid >= 0) return fmt::format("{} @ grid {}", where.what, where.grid);
  if (where.interval >= 1) return fmt::format("{} @ interval {}", where.what, where.interval);
  return where.what;
}

void NlpLayout::print(std::ostream& out, int maxGridPoints) const {
  out << fmt::format(
      "NLP layout: {} variables, {} constraints; {} intervals, {} grid points; per point "
      "{} states, {} controls, {} algebraic\n",
      numVariables(), numConstraints_, numIntervals_, numGrid_, count_[0], count_[1], count_[2]);
  for (int k = 0; k < numGrid_; ++k) {
    if (k >= maxGridPoints) {
      out << "  ...\n";
      break;
    }
    out << fmt::format("  grid {:4d}{}: variables [{}, {})", k, isMidpoint(k) ? " mid" : "    ",
                       pointOffset(k), pointOffset(k) + nz_);
    for (int c = 0; c < numPath_; ++c)
      if (pathRow(c, k) >= 0)
        out << fmt::format("; {} [{}, {})", pathNames_[c], pathRow(c, k),
                           pathRow(c, k) + pathSize_[c]);
    if (k > 0 && !isMidpoint(k))
      for (int s = 0; s < numStencils(); ++s) {
        const int r = stencilRow(k / pointsPerInterval_, s);
        out << fmt::format("; {} [{}, {})", stencils_[s].name, r, r + numOf(stencils_[s].kind));
      }
    out << "\n";
  }
  for (size_t e = 0; e < endpointRow_.size(); ++e)
    out << fmt::format("  endpoint {} [{}, {})\n", endpointNames_[e], endpointRow_[e],
                       endpointRow_[e] + endpointSize_[e]);
}

}  // namespace musco

#include "transcription/variables_at_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace musco {

std::vector<VariableAtBound> findVariablesAtBounds(const Transcription& transcription,
                                                   const Eigen::VectorXd& x,
                                                   double relativeTolerance, int maxGroups) {
  const int n = transcription.numVariables();
  std::vector<double> lower(n), upper(n);
  transcription.getVariableBounds(lower.data(), upper.data());
  const NlpLayout& layout = transcription.getLayout();
  const std::vector<double> times = transcription.calcGridTimes(x.data());
  const OcpProblem& problem = transcription.getProblem();
  // Keyed by (kind, index, side): a variable's two sides are two groups.
  std::map<std::tuple<int, int, bool>, VariableAtBound> groups;
  for (int kind = 0; kind < kNumVariableKinds; ++kind) {
    const auto vk = static_cast<VariableKind>(kind);
    for (int j = 0; j < layout.numOf(vk); ++j)
      for (int k = 0; k < layout.numGridPoints(); ++k) {
        const int i = layout.variable(vk, k, j);
        const double l = lower[i], u = upper[i];
        if (!(l < u)) continue;  // fixed
        const double range = std::isfinite(l) && std::isfinite(u) ? u - l : 0;
        for (const bool side : {true, false}) {
          const double bound = side ? u : l;
          if (!std::isfinite(bound)) continue;
          const double scale = range > 0 ? range : std::max(1.0, std::abs(bound));
          const double distance = side ? u - x[i] : x[i] - l;
          if (!(distance <= relativeTolerance * scale)) continue;
          auto [it, added] = groups.try_emplace({kind, j, side});
          VariableAtBound& g = it->second;
          if (added) {
            g.what = std::string(toString(vk)) + " '" + problem.getVariables(vk)[j].name + "'";
            g.upper = side;
            g.bound = bound;
            g.gridPoints = layout.numGridPoints();
            g.t0 = times[k];
          }
          ++g.points;
          g.t1 = times[k];
        }
      }
  }
  std::vector<VariableAtBound> out;
  for (auto& [key, g] : groups) out.push_back(g);
  std::stable_sort(out.begin(), out.end(), [](const VariableAtBound& a, const VariableAtBound& b) {
    if (a.points != b.points) return a.points > b.points;
    return a.upper && !b.upper;
  });
  if (static_cast<int>(out.size()) > maxGroups) out.resize(maxGroups);
  return out;
}

}  // namespace musco

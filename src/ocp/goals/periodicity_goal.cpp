#include "ocp/goals/periodicity_goal.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

std::shared_ptr<LinearFunction> makePeriodicityResidual(std::string name, int numPointVariables,
                                                        const std::vector<PeriodicityPair>& pairs) {
  if (pairs.empty()) throw Error("periodicity goal '" + name + "': no pair");
  std::vector<LinearTerm> terms;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const PeriodicityPair& p = pairs[i];
    if (p.initial < 0 || p.initial >= numPointVariables || p.final < 0 ||
        p.final >= numPointVariables)
      throw Error(fmt::format("periodicity goal '{}': pair {} names a column outside [0, {})", name,
                              i, numPointVariables));
    const int row = static_cast<int>(i);
    terms.push_back({row, numPointVariables + p.final, 1.0});
    terms.push_back({row, p.initial, p.negate ? 1.0 : -1.0});
  }
  return std::make_shared<LinearFunction>(std::move(name), 2 * numPointVariables,
                                          static_cast<int>(pairs.size()), std::move(terms));
}

}  // namespace musco

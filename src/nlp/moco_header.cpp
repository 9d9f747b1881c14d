#include "nlp/moco_header.hpp"

#include <fmt/format.h>

#include "common/error.hpp"

namespace musco {

std::vector<std::pair<std::string, std::string>> makeMocoHeader(
    const SolveResult& r, const MocoHeaderCounts& n, const std::vector<std::string>& termNames) {
  auto number = [](double v) { return fmt::format("{}", v); };
  std::vector<std::pair<std::string, std::string>> header = {
      {"num_states", std::to_string(n.states)},
      {"num_controls", std::to_string(n.controls)},
      {"num_multipliers", std::to_string(n.multipliers)},
      {"num_derivatives", std::to_string(n.derivatives)},
      {"num_parameters", std::to_string(n.parameters)},
      {"success", r.success ? "true" : "false"},
      {"status", r.statusText},
      {"objective", number(r.objective)},
      {"num_iterations", std::to_string(r.iterations)},
      {"solver_duration", number(r.solveTime)}};
  MUSCO_ASSERT(termNames.empty() || termNames.size() == r.objectiveTerms.size());
  for (size_t i = 0; i < r.objectiveTerms.size(); ++i)
    header.emplace_back(
        "objective_" + (termNames.empty() ? r.objectiveTerms[i].first : termNames[i]),
        number(r.objectiveTerms[i].second));
  return header;
}

}  // namespace musco

#include "ocp/goals/squared_variables_goals.hpp"

#include "common/error.hpp"

namespace musco {

std::shared_ptr<SumOfSquares> makeSumSquaredStatesGoal(std::string name, int numPointVariables,
                                                       const std::vector<int>& columns,
                                                       const std::vector<double>& weights) {
  if (columns.size() != weights.size())
    throw Error("sum of squared states '" + name + "': one weight per state expected");
  std::vector<SquaredTerm> terms;
  for (size_t j = 0; j < columns.size(); ++j) terms.push_back({columns[j], weights[j], 0.0});
  return std::make_shared<SumOfSquares>(std::move(name), numPointVariables, std::move(terms));
}

std::shared_ptr<SumOfSquares> makeSquaredVariablesRegularization(std::string name,
                                                                 int numPointVariables,
                                                                 const std::vector<int>& columns) {
  return makeSumSquaredStatesGoal(std::move(name), numPointVariables, columns,
                                  std::vector<double>(columns.size(), 1.0));
}

}  // namespace musco

#include "solve/solve_path_constraints.hpp"

#include "common/error.hpp"
#include "ocp/linear_function.hpp"
#include "solve/variable_lookup.hpp"

namespace musco {

void addPathConstraints(const ProblemFile& p, OcpProblem& ocp) {
  const std::vector<VariableKind> kinds = {VariableKind::State, VariableKind::Control,
                                           VariableKind::Algebraic};
  for (const PathConstraintEntry& c : p.pathConstraints) {
    std::vector<LinearTerm> terms;
    for (const auto& [path, coefficient] : c.terms) {
      const int column = findVariable(ocp, path, kinds);
      if (column < 0)
        throw InputError(p.file, c.termsWhere.line,
                         c.termsWhere.key + ": '" + path + "' is no variable of the problem (" +
                             listVariables(ocp, kinds) + ")");
      terms.push_back({0, column, coefficient});
    }
    ocp.addPathConstraint(
        std::make_shared<LinearFunction>(c.name, ocp.numPointVariables(), 1, std::move(terms)),
        {c.bounds.lower}, {c.bounds.upper}, c.atMidpoints);
  }
}

}  // namespace musco

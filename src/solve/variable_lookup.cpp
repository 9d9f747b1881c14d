#include "solve/variable_lookup.hpp"

namespace musco {

int findVariable(const OcpProblem& ocp, const std::string& path,
                 const std::vector<VariableKind>& kinds) {
  for (VariableKind kind : kinds) {
    const std::vector<VariableInfo>& vars = ocp.getVariables(kind);
    for (size_t j = 0; j < vars.size(); ++j)
      if (vars[j].name == path) return ocp.offsetOf(kind) + static_cast<int>(j);
  }
  return -1;
}

std::string listVariables(const OcpProblem& ocp, const std::vector<VariableKind>& kinds) {
  std::string list;
  for (VariableKind kind : kinds)
    for (const VariableInfo& v : ocp.getVariables(kind))
      list += (list.empty() ? "" : ", ") + v.name;
  return list;
}

}  // namespace musco

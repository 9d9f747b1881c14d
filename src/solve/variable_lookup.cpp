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

AlgebraicRole algebraicRole(const std::string& path) {
  const size_t slash = path.rfind('/');
  const std::string last = slash == std::string::npos ? path : path.substr(slash + 1);
  if (path.rfind("/jointset/", 0) == 0 && last == "accel") return AlgebraicRole::Acceleration;
  if (path.rfind("/constraintset/", 0) == 0) {
    if (last.rfind("lambda_", 0) == 0) return AlgebraicRole::Multiplier;
    if (last.rfind("gamma_", 0) == 0) return AlgebraicRole::VelocityCorrection;
  }
  return AlgebraicRole::Other;
}

std::vector<int> algebraicColumns(const OcpProblem& ocp, AlgebraicRole role) {
  std::vector<int> columns;
  const std::vector<VariableInfo>& vars = ocp.getVariables(VariableKind::Algebraic);
  for (size_t j = 0; j < vars.size(); ++j)
    if (algebraicRole(vars[j].name) == role)
      columns.push_back(ocp.offsetOf(VariableKind::Algebraic) + static_cast<int>(j));
  return columns;
}

std::string listVariables(const OcpProblem& ocp, const std::vector<VariableKind>& kinds) {
  std::string list;
  for (VariableKind kind : kinds)
    for (const VariableInfo& v : ocp.getVariables(kind))
      list += (list.empty() ? "" : ", ") + v.name;
  return list;
}

}  // namespace musco

#include "solve/solve_parameters.hpp"

#include "common/error.hpp"

namespace musco {

std::vector<BodyMassParameter> addParameters(const ProblemFile& p, const SolveModel& m,
                                             OcpProblem& ocp) {
  std::vector<BodyMassParameter> masses;
  const std::string prefix = "/bodyset/", suffix = "/mass";
  for (const ParameterEntry& e : p.parameters) {
    auto fail = [&](const std::string& what) {
      throw InputError(p.file, e.where.line, e.where.key + ": " + what);
    };
    const bool shaped = e.path.size() > prefix.size() + suffix.size() &&
                        e.path.compare(0, prefix.size(), prefix) == 0 &&
                        e.path.compare(e.path.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (!shaped) fail("expected a body mass, \"/bodyset/<body>/mass\"");
    const std::string body =
        e.path.substr(prefix.size(), e.path.size() - prefix.size() - suffix.size());
    int index = -1;
    for (size_t b = 1; b < m.spec.bodies.size(); ++b)
      if (m.spec.bodies[b].name == body) index = static_cast<int>(b);
    if (index < 0) fail("the model has no body '" + body + "'");
    if (!(m.spec.bodies[index].mass > 0))
      fail("body '" + body +
           "' has no mass in the model (its mass centre and inertia per unit "
           "mass must be known)");
    if (e.bounds.lower < 0) fail("a mass's bounds must not be negative");
    for (const BodyMassParameter& other : masses)
      if (other.body == index) fail("body '" + body + "' is a parameter twice");
    const double guess = e.guess.value_or(0.5 * (e.bounds.lower + e.bounds.upper));
    const int j = ocp.addParameter({e.path, e.bounds, {}, {}, guess});
    masses.push_back({index, ocp.offsetOf(VariableKind::Parameter) + j});
  }
  return masses;
}

}  // namespace musco

#include "solve/solve_constraints.hpp"

#include "common/error.hpp"
#include "dynamics/kinematic_constraint_function.hpp"

namespace musco {

SolveConstraints addConstraintVariables(const ProblemFile& p, const SolveModel& m,
                                        OcpProblem& ocp) {
  SolveConstraints c;
  const bool hermite = p.transcription.scheme == Scheme::HermiteSimpson;
  for (const ConstraintEntry& e : p.constraints) {
    auto fail = [&](const std::string& what) {
      throw InputError(p.file, e.where.line, e.where.key + ": " + what);
    };
    if (p.dynamicsMode != "implicit")
      fail(
          "kinematic constraints need dynamics.mode = 'implicit' (their multipliers enter the "
          "implicit residual)");
    PointOnLine line;
    for (size_t b = 1; b < m.spec.bodies.size(); ++b)
      if (m.spec.bodies[b].name == e.body) line.body = static_cast<int>(b);
    if (line.body < 0) fail("the model has no body '" + e.body + "'");
    line.station = Eigen::Vector3d(e.station[0], e.station[1], e.station[2]);
    line.point = Eigen::Vector3d(e.point[0], e.point[1], e.point[2]);
    line.normals.resize(3, static_cast<Eigen::Index>(e.normals.size()));
    for (size_t k = 0; k < e.normals.size(); ++k)
      line.normals.col(static_cast<Eigen::Index>(k)) =
          Eigen::Vector3d(e.normals[k][0], e.normals[k][1], e.normals[k][2]);
    c.lines.push_back(line);
    const std::string path = "/constraintset/" + e.name + "/";
    for (size_t k = 0; k < e.normals.size(); ++k) {
      const std::string row = std::to_string(k);
      c.multipliers.push_back(ocp.offsetOf(VariableKind::Algebraic) +
                              ocp.addAlgebraic({path + "lambda_" + row, {-1000, 1000}, {}, {}, 0}));
    }
    if (!hermite) continue;
    for (size_t k = 0; k < e.normals.size(); ++k) {
      VariableInfo gamma{path + "gamma_" + std::to_string(k), {-0.1, 0.1}, {}, {}, 0};
      gamma.midpointOnly = true;
      c.corrections.push_back(ocp.offsetOf(VariableKind::Algebraic) + ocp.addAlgebraic(gamma));
    }
  }
  return c;
}

void addConstraintFunctions(const ProblemFile& p, const SolveConstraints& c,
                            const std::function<MultibodyEvaluator()>& evaluator,
                            const std::vector<int>& q, const std::vector<int>& accelerations,
                            OcpProblem& ocp) {
  if (c.lines.empty()) return;
  const int nz = ocp.numPointVariables();
  const bool hermite = p.transcription.scheme == Scheme::HermiteSimpson;
  ocp.addPathConstraint(
      std::make_shared<KinematicConstraintFunction>(evaluator(), nz, ConstraintLevel::Position),
      /*atMidpoints=*/hermite);
  if (!hermite) return;
  ocp.addPathConstraint(
      std::make_shared<KinematicConstraintFunction>(evaluator(), nz, ConstraintLevel::Velocity));
  ocp.addPathConstraint(std::make_shared<KinematicConstraintFunction>(
      evaluator(), nz, ConstraintLevel::Acceleration, accelerations));
  ocp.setMidpointCorrection(
      std::make_shared<VelocityCorrectionFunction>(evaluator(), nz, c.corrections), q);
}

}  // namespace musco

#include "track/kinematics_tracking_problem.hpp"

#include "inverse/inverse_pipeline.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"
#include "ocp/constraints/state_deviation_constraint.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/sum_of_squares.hpp"

namespace musco {

KinematicsTrackingProblem::KinematicsTrackingProblem() = default;
KinematicsTrackingProblem::~KinematicsTrackingProblem() = default;
KinematicsTrackingProblem::KinematicsTrackingProblem(KinematicsTrackingProblem&&) noexcept =
    default;

KinematicsTrackingProblem buildKinematicsTracking(const InverseCase& c,
                                                  const Eigen::MatrixXd& inverse,
                                                  const KinematicsTrackingOptions& options) {
  const MuscleRedundancyProblem& ip = *c.problem;
  const std::vector<double>& times = ip.getData().times;
  const MuscleLayout& il = ip.getLayout();
  KinematicsTrackingProblem t;

  MusculoskeletalModel model;
  model.spec = &c.spec;
  model.model = c.model.get();
  model.coordinates = ip.getData().coordinateIndices;
  model.actuators = c.actuatorIndices;
  model.muscles = ip.getMuscles();
  model.muscleIndices = c.muscleIndices;
  model.geometry = c.geometry.get();
  model.loads = c.loads.get();
  t.dynamics = std::make_unique<MusculoskeletalProblem>(std::move(model), options.implicit);
  const MusculoskeletalProblem& d = *t.dynamics;
  MusculoskeletalVariables vars = d.defaultVariables();
  // The inverse's bounds on muscles and actuators (its ActuatorControl bounds, e.g. reserves).
  for (size_t a = 0; a < ip.getActuators().size(); ++a)
    vars.controls[a].bounds = {ip.getActuators()[a].minControl, ip.getActuators()[a].maxControl};

  t.ocp = std::make_unique<OcpProblem>(times.front(), times.back());
  OcpProblem& ocp = *t.ocp;
  d.addVariables(ocp, vars);
  d.addDynamics(ocp);
  ocp.setGridTimes(times);
  const int nz = ocp.numPointVariables(), n = d.numCoordinates();
  const int M = static_cast<int>(ip.getMuscles().size());

  // The inverse's costs and initial-activation constraint, on this layout.
  const MuscleRedundancyOptions costs;  // the inverse case's (InverseOptions sets the defaults)
  std::vector<SquaredTerm> excitations, actuators, derivatives;
  for (int m = 0; m < M; ++m) {
    excitations.push_back({d.muscleColumns(m).excitation, costs.excitationWeight});
    if (d.muscleColumns(m).tendonForceDerivative >= 0)
      derivatives.push_back({d.muscleColumns(m).tendonForceDerivative, 1.0});
  }
  for (size_t a = 0; a < ip.getActuators().size(); ++a)
    if (ip.getActuators()[a].weight != 0)
      actuators.push_back({d.actuatorColumn(static_cast<int>(a)), ip.getActuators()[a].weight});
  if (!excitations.empty())
    ocp.addCost(std::make_shared<SumOfSquares>("excitation_effort", nz, excitations));
  if (!actuators.empty())
    ocp.addCost(std::make_shared<SumOfSquares>("actuator_effort", nz, actuators));
  if (!derivatives.empty())
    ocp.addCost(std::make_shared<SumOfSquares>("implicit_derivatives", nz, derivatives),
                costs.implicitDerivativeWeight);
  std::vector<LinearTerm> link;
  int row = 0;
  for (int m = 0; m < M; ++m) {
    if (!d.muscleColumns(m).activationIsState) continue;
    link.push_back({row, d.muscleColumns(m).activation, 1.0});
    link.push_back({row, d.muscleColumns(m).excitation, -1.0});
    ++row;
  }
  if (row > 0)
    ocp.addEndpointConstraint(
        std::make_shared<LinearFunction>("initial_activation", 2 * nz, row, link));

  // Tracking of the splines at the grid times.
  const int G = static_cast<int>(times.size());
  Eigen::MatrixXd values(G, n), speeds(G, n), accelerations(G, n);
  Eigen::VectorXd q, u, udot;
  for (int k = 0; k < G; ++k) {
    c.kinematics->calc(times[k], q, u, udot);
    for (int i = 0; i < n; ++i) {
      const int j = ip.getData().coordinateIndices[i];
      values(k, i) = q[j];
      speeds(k, i) = u[j];
      accelerations(k, i) = udot[j];
    }
  }
  std::vector<int> qColumns, uColumns;
  for (int i = 0; i < n; ++i) {
    qColumns.push_back(d.qColumn(i));
    uColumns.push_back(d.uColumn(i));
  }
  ocp.addCost(std::make_shared<StateTrackingGoal>("value_tracking", nz, qColumns,
                                                  std::vector<double>(n, 1.0), values),
              options.valueWeight);
  if (options.speedWeight > 0)
    ocp.addCost(std::make_shared<StateTrackingGoal>("speed_tracking", nz, uColumns,
                                                    std::vector<double>(n, 1.0), speeds),
                options.speedWeight);
  if (options.valueTolerance >= 0) {
    std::vector<std::string> names;
    for (int i = 0; i < n; ++i) names.push_back(vars.states[d.qColumn(i)].name);
    ocp.addPathConstraint(std::make_shared<StateDeviationConstraint>("kinematics", nz, qColumns,
                                                                     values, std::move(names)),
                          std::vector<double>(n, -options.valueTolerance),
                          std::vector<double>(n, options.valueTolerance), /*atMidpoints=*/true);
  }
  ocp.validate();
  t.transcription = createTranscription(ocp, c.transcriptionOptions);

  // Guess: the splines and the inverse solution.
  t.guess = Eigen::MatrixXd::Zero(G, nz);
  for (int i = 0; i < n; ++i) {
    t.guess.col(d.qColumn(i)) = values.col(i);
    t.guess.col(d.uColumn(i)) = speeds.col(i);
    if (options.implicit)
      t.guess.col(ocp.offsetOf(VariableKind::Algebraic) + i) = accelerations.col(i);
  }
  for (int m = 0; m < M; ++m) {
    const MuscleColumns& to = d.muscleColumns(m);
    const MuscleColumns& from = il.muscles[m];
    t.guess.col(to.excitation) = inverse.col(from.excitation);
    if (to.activationIsState) t.guess.col(to.activation) = inverse.col(from.activation);
    if (to.normTendonForce >= 0) {
      t.guess.col(to.normTendonForce) = inverse.col(from.normTendonForce);
      t.guess.col(to.tendonForceDerivative) = inverse.col(from.tendonForceDerivative);
    }
  }
  for (size_t a = 0; a < ip.getActuators().size(); ++a)
    t.guess.col(d.actuatorColumn(static_cast<int>(a))) = inverse.col(il.actuatorColumns[a]);
  return t;
}

}  // namespace musco

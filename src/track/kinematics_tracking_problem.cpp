#include "track/kinematics_tracking_problem.hpp"

#include "common/error.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"
#include "ocp/constraints/state_deviation_constraint.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/sum_of_squares.hpp"
#include "solve/solve_guess.hpp"

namespace musco {

KinematicsTrackingProblem::KinematicsTrackingProblem() = default;
KinematicsTrackingProblem::~KinematicsTrackingProblem() = default;
KinematicsTrackingProblem::KinematicsTrackingProblem(KinematicsTrackingProblem&&) noexcept =
    default;
KinematicsTrackingProblem& KinematicsTrackingProblem::operator=(
    KinematicsTrackingProblem&&) noexcept = default;

namespace {

/// The costs of the inverse problem (MuscleRedundancyProblem) on this layout: excitation and
/// actuator effort, the implicit-derivative term, a(t0) = e(t0).
void addInverseCosts(const InverseCase& c, const MusculoskeletalProblem& d, OcpProblem& ocp,
                     std::vector<std::string>& names) {
  const MuscleRedundancyProblem& ip = *c.problem;
  const int nz = ocp.numPointVariables();
  const int M = static_cast<int>(ip.getMuscles().size());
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
  if (!excitations.empty()) {
    ocp.addCost(std::make_shared<SumOfSquares>("excitation_effort", nz, excitations));
    names.push_back("excitation_effort");
  }
  if (!actuators.empty()) {
    ocp.addCost(std::make_shared<SumOfSquares>("actuator_effort", nz, actuators));
    names.push_back("actuator_effort");
  }
  if (!derivatives.empty()) {
    ocp.addCost(std::make_shared<SumOfSquares>("implicit_derivatives", nz, derivatives),
                costs.implicitDerivativeWeight);
    names.push_back("implicit_derivatives");
  }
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
}

/// MocoTrack's control effort w_c ∫ Σ_controls x² (MocoControlGoal) and, when asked, w_a ∫ Σ a².
void addControlEffort(const KinematicsTrackingOptions& o, const MusculoskeletalProblem& d,
                      OcpProblem& ocp, std::vector<std::string>& names) {
  const int nz = ocp.numPointVariables();
  std::vector<SquaredTerm> controls, activations, derivatives;
  for (int j = 0; j < ocp.numControls(); ++j)
    controls.push_back({ocp.offsetOf(VariableKind::Control) + j, 1.0});
  for (size_t m = 0; m < d.model().muscles.size(); ++m) {
    const MuscleColumns& c = d.muscleColumns(static_cast<int>(m));
    if (c.activationIsState) activations.push_back({c.activation, 1.0});
    if (c.tendonForceDerivative >= 0) derivatives.push_back({c.tendonForceDerivative, 1.0});
  }
  if (o.controlWeight > 0 && !controls.empty()) {
    ocp.addCost(std::make_shared<SumOfSquares>("control_effort", nz, controls), o.controlWeight);
    names.push_back("control_effort");
  }
  if (o.activationWeight > 0 && !activations.empty()) {
    ocp.addCost(std::make_shared<SumOfSquares>("activation_effort", nz, activations),
                o.activationWeight);
    names.push_back("activation_effort");
  }
  if (o.implicitDerivativeWeight > 0 && !derivatives.empty()) {
    ocp.addCost(std::make_shared<SumOfSquares>("implicit_derivatives", nz, derivatives),
                o.implicitDerivativeWeight);
    names.push_back("implicit_derivatives");
  }
}

std::vector<double> weightsOr1(const std::vector<double>& w, int n, const char* what) {
  if (w.empty()) return std::vector<double>(n, 1.0);
  if (static_cast<int>(w.size()) != n)
    throw Error(std::string("kinematics tracking: ") + what + " needs one weight per coordinate");
  return w;
}

}  // namespace

KinematicsTrackingProblem buildKinematicsTracking(const InverseCase& c,
                                                  const Eigen::MatrixXd* inverse,
                                                  const KinematicsTrackingOptions& options) {
  using Guess = KinematicsTrackingOptions::Guess;
  if (options.guess == Guess::Inverse && !inverse)
    throw Error("kinematics tracking: the inverse guess needs the inverse trajectory");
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
  MusculoskeletalProblem::Extras extras;
  extras.curvature = options.curvature;
  d.addDynamics(ocp, extras);
  ocp.setGridTimes(times);
  const int nz = ocp.numPointVariables(), n = d.numCoordinates();
  const int M = static_cast<int>(ip.getMuscles().size());

  if (options.costs == KinematicsTrackingOptions::Costs::Inverse)
    addInverseCosts(c, d, ocp, t.costNames);
  else
    addControlEffort(options, d, ocp, t.costNames);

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
  // One goal over q (and u): Moco's single state_tracking goal, per-column weights W·w.
  std::vector<int> qColumns, columns;
  std::vector<double> weights;
  const std::vector<double> wq = weightsOr1(options.valueWeights, n, "values");
  const std::vector<double> wu = weightsOr1(options.speedWeights, n, "speeds");
  for (int i = 0; i < n; ++i) {
    qColumns.push_back(d.qColumn(i));
    columns.push_back(d.qColumn(i));
    weights.push_back(options.valueWeight * wq[i]);
  }
  Eigen::MatrixXd reference = values;
  if (options.speedWeight > 0) {
    reference.conservativeResize(G, 2 * n);
    for (int i = 0; i < n; ++i) {
      columns.push_back(d.uColumn(i));
      weights.push_back(options.speedWeight * wu[i]);
      reference.col(n + i) = speeds.col(i);
    }
  }
  ocp.addCost(std::make_shared<StateTrackingGoal>("state_tracking", nz, std::move(columns),
                                                  std::move(weights), std::move(reference)));
  t.costNames.push_back("state_tracking");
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
  t.referenceValues = values;
  t.referenceSpeeds = speeds;

  t.guess = calcBoundsGuess(ocp, times);
  if (options.guess == Guess::Bounds) return t;
  for (int i = 0; i < n; ++i) {
    t.guess.col(d.qColumn(i)) = values.col(i);
    t.guess.col(d.uColumn(i)) = speeds.col(i);
    if (options.implicit)
      t.guess.col(ocp.offsetOf(VariableKind::Algebraic) + i) = accelerations.col(i);
  }
  if (options.guess == Guess::Reference) return t;
  const Eigen::MatrixXd& z = *inverse;
  for (int m = 0; m < M; ++m) {
    const MuscleColumns& to = d.muscleColumns(m);
    const MuscleColumns& from = il.muscles[m];
    t.guess.col(to.excitation) = z.col(from.excitation);
    if (to.activationIsState) t.guess.col(to.activation) = z.col(from.activation);
    if (to.normTendonForce >= 0) {
      t.guess.col(to.normTendonForce) = z.col(from.normTendonForce);
      t.guess.col(to.tendonForceDerivative) = z.col(from.tendonForceDerivative);
    }
  }
  for (size_t a = 0; a < ip.getActuators().size(); ++a)
    t.guess.col(d.actuatorColumn(static_cast<int>(a))) = z.col(il.actuatorColumns[a]);
  return t;
}

}  // namespace musco

#include "inverse/muscle_redundancy_problem.hpp"

#include <algorithm>

#include "common/error.hpp"
#include "dynamics/muscle_dynamics_function.hpp"
#include "inverse/force_balance_function.hpp"
#include "inverse/tendon_equilibrium_function.hpp"
#include "ocp/goals/scaled_tracking_residual.hpp"
#include "ocp/linear_function.hpp"
#include "ocp/squared_residual.hpp"
#include "ocp/sum_of_squares.hpp"

namespace musco {
namespace {

MuscleLayout makeLayout(const std::vector<DeGrooteFregly2016Muscle>& muscles, int numActuators) {
  MuscleLayout layout;
  const int M = static_cast<int>(muscles.size());
  layout.muscles.resize(M);
  int states = 0;
  for (int m = 0; m < M; ++m)
    if (!muscles[m].ignoresActivationDynamics()) {
      layout.muscles[m].activation = states++;
      layout.muscles[m].activationIsState = true;
    }
  for (int m = 0; m < M; ++m)
    if (!muscles[m].isTendonRigid()) layout.muscles[m].normTendonForce = states++;
  layout.numStates = states;
  int col = states;
  for (int m = 0; m < M; ++m) {
    layout.muscles[m].excitation = col++;
    if (!layout.muscles[m].activationIsState)
      layout.muscles[m].activation = layout.muscles[m].excitation;
  }
  for (int a = 0; a < numActuators; ++a) layout.actuatorColumns.push_back(col++);
  layout.numControls = col - states;
  for (int m = 0; m < M; ++m)
    if (!muscles[m].isTendonRigid()) layout.muscles[m].tendonForceDerivative = col++;
  layout.numAlgebraic = col - states - layout.numControls;
  return layout;
}

}  // namespace

MuscleRedundancyProblem::MuscleRedundancyProblem(std::vector<DeGrooteFregly2016Muscle> muscles,
                                                 std::vector<ActuatorControl> actuators,
                                                 MuscleRedundancyData data,
                                                 const MuscleRedundancyOptions& options)
    : muscles_(std::move(muscles)), actuators_(std::move(actuators)), data_(std::move(data)) {
  const int M = static_cast<int>(muscles_.size());
  const int A = static_cast<int>(actuators_.size());
  data_.validate(M, A);
  layout_ = makeLayout(muscles_, A);
  if (options.emg) {
    emg_ = options.emg;
    layout_.numParameters = static_cast<int>(emg_->reference.channels.size());
  }
  const int nz = layout_.numPointVariables();

  ocp_ = std::make_unique<OcpProblem>(data_.times.front(), data_.times.back());
  // Variables in the layout's order: states (activations, then tendon forces), controls
  // (excitations, then actuators), algebraic (tendon force derivatives).
  for (int m = 0; m < M; ++m)
    if (layout_.muscles[m].activationIsState)
      ocp_->addState({"/forceset/" + muscles_[m].getName() + "/activation",
                      {muscles_[m].getMinControl(), muscles_[m].getMaxControl()}});
  for (int m = 0; m < M; ++m)
    if (layout_.muscles[m].normTendonForce >= 0)
      ocp_->addState({"/forceset/" + muscles_[m].getName() + "/normalized_tendon_force",
                      options.normTendonForceBounds});
  for (int m = 0; m < M; ++m)
    ocp_->addControl({"/forceset/" + muscles_[m].getName(),
                      {muscles_[m].getMinControl(), muscles_[m].getMaxControl()}});
  for (const ActuatorControl& a : actuators_)
    ocp_->addControl({"/forceset/" + a.name, {a.minControl, a.maxControl}});
  for (int m = 0; m < M; ++m)
    if (layout_.muscles[m].tendonForceDerivative >= 0)
      ocp_->addAlgebraic(
          {"/forceset/" + muscles_[m].getName() + "/implicitderiv_normalized_tendon_force",
           options.implicitDerivativeBounds});
  if (emg_) {
    const Bounds& b = emg_->scaleBounds;
    const double guess = std::clamp(0.5, b.lower, b.upper);
    for (const TrackedEmgChannel& channel : emg_->reference.channels)
      ocp_->addParameter({"emg_scale_" + channel.name, b, {}, {}, guess});
  }
  ocp_->setGridTimes(data_.times);

  if (layout_.numStates > 0)
    ocp_->setDynamics(std::make_shared<MuscleDynamicsFunction>(muscles_, layout_));

  forceBalance_ = std::make_shared<ForceBalanceFunction>(muscles_, layout_, data_);
  ocp_->addPathConstraint(forceBalance_, /*atMidpoints=*/true);
  auto equilibrium = std::make_shared<TendonEquilibriumFunction>(muscles_, layout_, data_);
  if (equilibrium->numOutputs() > 0) ocp_->addPathConstraint(equilibrium, /*atMidpoints=*/true);

  // Costs, one term each so the summary can report them separately.
  std::vector<SquaredTerm> excitations, actuatorTerms, derivatives, activations;
  for (int m = 0; m < M; ++m) {
    excitations.push_back({layout_.muscles[m].excitation, options.excitationWeight});
    if (layout_.muscles[m].tendonForceDerivative >= 0)
      derivatives.push_back({layout_.muscles[m].tendonForceDerivative, 1.0});
    if (layout_.muscles[m].activationIsState)
      activations.push_back({layout_.muscles[m].activation, 1.0});
  }
  for (int a = 0; a < A; ++a)
    if (actuators_[a].weight != 0)
      actuatorTerms.push_back({layout_.actuatorColumns[a], actuators_[a].weight});
  if (!excitations.empty())
    ocp_->addCost(std::make_shared<SumOfSquares>("excitation_effort", nz, excitations));
  if (!actuatorTerms.empty())
    ocp_->addCost(std::make_shared<SumOfSquares>("actuator_effort", nz, actuatorTerms));
  if (!derivatives.empty() && options.implicitDerivativeWeight != 0)
    ocp_->addCost(std::make_shared<SumOfSquares>("implicit_derivatives", nz, derivatives),
                  options.implicitDerivativeWeight);
  if (!activations.empty() && options.activationWeight != 0)
    ocp_->addCost(std::make_shared<SumOfSquares>("activation", nz, activations),
                  options.activationWeight);

  if (emg_) addEmg();

  // a_m(t0) = e_m(t0): inputs are [z_0 | z_N].
  std::vector<LinearTerm> link;
  int row = 0;
  for (int m = 0; m < M; ++m) {
    if (!layout_.muscles[m].activationIsState) continue;
    link.push_back({row, layout_.muscles[m].activation, 1.0});
    link.push_back({row, layout_.muscles[m].excitation, -1.0});
    ++row;
  }
  if (row > 0)
    ocp_->addEndpointConstraint(
        std::make_shared<LinearFunction>("initial_activation", 2 * nz, row, link));
  ocp_->validate();
}

void MuscleRedundancyProblem::addEmg() {
  const int G = data_.numGridPoints();
  std::vector<int> columns, scaleColumns;
  std::vector<std::string> names;
  std::vector<Eigen::VectorXd> references;
  for (size_t c = 0; c < emg_->reference.channels.size(); ++c) {
    const TrackedEmgChannel& channel = emg_->reference.channels[c];
    if (static_cast<int>(channel.values.size()) != G)
      throw Error("EMG channel '" + channel.name + "' is not on the problem's grid");
    for (int m : channel.muscles) {
      columns.push_back(layout_.muscles[m].excitation);
      scaleColumns.push_back(layout_.parameterColumn(static_cast<int>(c)));
      names.push_back(muscles_[m].getName() + " − s·" + channel.name);
      references.push_back(Eigen::Map<const Eigen::VectorXd>(channel.values.data(), G));
    }
  }
  Eigen::MatrixXd reference(G, static_cast<Eigen::Index>(references.size()));
  for (size_t j = 0; j < references.size(); ++j)
    reference.col(static_cast<Eigen::Index>(j)) = references[j];
  const int nz = layout_.numPointVariables();
  if (emg_->weight > 0) {
    auto residual = std::make_shared<ScaledTrackingResidual>("emg_tracking", nz, columns,
                                                             scaleColumns, reference, names);
    ocp_->addCost(
        std::make_shared<SquaredResidual>(residual, std::vector<double>(columns.size(), 1.0)),
        emg_->weight);
  }
  if (emg_->mode == EmgMode::Bound) {
    auto band = std::make_shared<ScaledTrackingResidual>("emg band", nz, columns, scaleColumns,
                                                         reference, names);
    ocp_->addPathConstraint(band, std::vector<double>(columns.size(), -emg_->band),
                            std::vector<double>(columns.size(), emg_->band),
                            /*atMidpoints=*/true);
  }
}

Eigen::MatrixXd MuscleRedundancyProblem::calcInitialGuess(double activationGuess) const {
  const int G = data_.numGridPoints();
  Eigen::MatrixXd guess = Eigen::MatrixXd::Zero(G, layout_.numPointVariables());
  for (size_t m = 0; m < muscles_.size(); ++m) {
    const MuscleColumns& c = layout_.muscles[m];
    const double a =
        std::clamp(activationGuess, muscles_[m].getMinControl(), muscles_[m].getMaxControl());
    for (int k = 0; k < G; ++k) {
      guess(k, c.excitation) = a;
      guess(k, c.activation) = a;
      if (c.normTendonForce >= 0) {
        double x = 0.0;
        try {
          x = muscles_[m].calcEquilibriumNormTendonForce(data_.muscleLengths(k, m),
                                                         data_.muscleSpeeds(k, m), a);
        } catch (const std::exception&) {
          x = 0.0;  // no equilibrium in [0, 5] (e.g. a slack muscle shortening fast)
        }
        guess(k, c.normTendonForce) = x;
      }
    }
  }
  const auto& parameters = ocp_->getVariables(VariableKind::Parameter);
  for (size_t j = 0; j < parameters.size(); ++j)
    guess.col(layout_.parameterColumn(static_cast<int>(j))).setConstant(parameters[j].guess);
  return guess;
}

}  // namespace musco

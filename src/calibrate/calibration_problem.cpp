#include "calibrate/calibration_problem.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "calibrate/fiber_length_targets.hpp"
#include "calibrate/trial_function.hpp"
#include "common/error.hpp"
#include "inverse/static_optimization_guess.hpp"
#include "inverse/tendon_equilibrium_function.hpp"
#include "ocp/squared_residual.hpp"
#include "ocp/stacked_function.hpp"
#include "ocp/sum_of_squares.hpp"
#include "transcription/mesh.hpp"

namespace musco {

const char* toString(MuscleParameter parameter) {
  switch (parameter) {
    case MuscleParameter::OptimalFiberLength:
      return "optimal_fiber_length";
    case MuscleParameter::TendonSlackLength:
      return "tendon_slack_length";
    case MuscleParameter::TendonStiffness:
      return "tendon_stiffness";
  }
  return "?";
}

namespace {

void checkTrials(const std::vector<CalibrationTrial>& trials) {
  if (trials.empty()) throw InputError("calibration: no trials");
  std::vector<std::string> names;
  for (const CalibrationTrial& t : trials) names.push_back(t.name);
  const InverseCase& first = *trials.front().inverseCase;
  const auto& muscles = first.problem->getMuscles();
  const int points = first.problem->getData().numGridPoints();
  for (size_t i = 1; i < trials.size(); ++i) {
    const InverseCase& t = *trials[i].inverseCase;
    const auto& other = t.problem->getMuscles();
    if (other.size() != muscles.size())
      throw InputError(fmt::format(
          "calibration: trial '{}' has {} muscles in its problem, trial '{}' has {}: the trials "
          "must be of one model with the same options",
          names[i], other.size(), names[0], muscles.size()));
    for (size_t m = 0; m < muscles.size(); ++m)
      if (other[m].getName() != muscles[m].getName() ||
          other[m].getMaxIsometricForce() != muscles[m].getMaxIsometricForce() ||
          other[m].getParameters().optimalFiberLength !=
              muscles[m].getParameters().optimalFiberLength ||
          other[m].getParameters().tendonSlackLength !=
              muscles[m].getParameters().tendonSlackLength)
        throw InputError(fmt::format(
            "calibration: muscle {} of trial '{}' ('{}') differs from trial '{}' ('{}'): the "
            "trials must share one model",
            m + 1, names[i], other[m].getName(), names[0], muscles[m].getName()));
    if (t.problem->getData().numGridPoints() != points ||
        t.transcriptionOptions.scheme != first.transcriptionOptions.scheme)
      throw InputError(fmt::format(
          "calibration: trial '{}' has {} grid points, trial '{}' {}: every trial needs the "
          "same number of mesh intervals and the same transcription",
          names[i], t.problem->getData().numGridPoints(), names[0], points));
  }
}

int findMuscle(const std::vector<DeGrooteFregly2016Muscle>& muscles, const std::string& name) {
  for (size_t m = 0; m < muscles.size(); ++m)
    if (muscles[m].getName() == name) return static_cast<int>(m);
  std::string known;
  for (const auto& m : muscles) known += (known.empty() ? "" : ", ") + m.getName();
  throw InputError(
      fmt::format("calibration: '{}' is not a muscle of the problem (muscles: {})", name, known));
}

}  // namespace

CalibrationProblem::CalibrationProblem(std::vector<CalibrationTrial> trials,
                                       const CalibrationSpec& spec)
    : trials_(std::move(trials)) {
  checkTrials(trials_);
  const auto& muscles = getTrial(0).problem->getMuscles();
  ocp_ = std::make_unique<OcpProblem>(0.0, 1.0);

  // Variables, kind by kind, trial by trial; then the shared parameters.
  std::vector<std::vector<std::pair<VariableKind, int>>> local(trials_.size());
  for (int k = 0; k < kNumVariableKinds; ++k) {
    const auto kind = static_cast<VariableKind>(k);
    for (size_t i = 0; i < trials_.size(); ++i) {
      const OcpProblem& trial = getTrial(static_cast<int>(i)).problem->getOcp();
      for (VariableInfo info : trial.getVariables(kind)) {
        info.name = trials_[i].name + ":" + info.name;
        int index = -1;
        switch (kind) {
          case VariableKind::State:
            index = ocp_->addState(info);
            break;
          case VariableKind::Control:
            index = ocp_->addControl(info);
            break;
          case VariableKind::Algebraic:
            index = ocp_->addAlgebraic(info);
            break;
          case VariableKind::Parameter:
            index = ocp_->addParameter(info);
            break;
        }
        local[i].push_back({kind, index});
      }
    }
  }
  std::vector<MuscleParameterColumns> parameterColumns(muscles.size(), {-1, -1, -1});
  std::vector<std::pair<CalibrationParameter, int>> added;  // with the parameter index
  for (const std::string& name : spec.muscles) {
    const int m = findMuscle(muscles, name);
    for (size_t i = 0; i < trials_.size(); ++i)
      if (getTrial(static_cast<int>(i)).problem->getLayout().muscles[m].normTendonForce < 0)
        throw InputError(fmt::format(
            "muscle '{}' has a rigid tendon in trial '{}': calibration needs compliant tendons "
            "(tendon = \"implicit\")",
            name, trials_[i].name));
    const double kT = nominalParameterValues(muscles[m]).tendonStiffness;
    const Bounds scaled[kNumMuscleParameters] = {
        spec.optimalFiberLengthScale,
        spec.tendonSlackLengthScale,
        {spec.tendonStiffnessScale.lower * kT, spec.tendonStiffnessScale.upper * kT}};
    for (int p = 0; p < kNumMuscleParameters; ++p) {
      if (!spec.estimate[p]) continue;
      const auto kind = static_cast<MuscleParameter>(p);
      CalibrationParameter parameter{name, m, kind, p == 2 ? kT : 1.0, -1};
      const int index = ocp_->addParameter(
          {"/forceset/" + name + "/" + toString(kind), scaled[p], {}, {}, parameter.nominal});
      added.push_back({parameter, index});
    }
  }
  const int parameterOffset = ocp_->offsetOf(VariableKind::Parameter);
  for (auto& [parameter, index] : added) {
    parameter.column = parameterOffset + index;
    parameterColumns[parameter.muscleIndex][static_cast<int>(parameter.kind)] = parameter.column;
    parameters_.push_back(parameter);
  }
  const int n = ocp_->numPointVariables();
  columns_.resize(trials_.size());
  for (size_t i = 0; i < trials_.size(); ++i)
    for (const auto& [kind, index] : local[i]) columns_[i].push_back(ocp_->offsetOf(kind) + index);

  // Functions, each trial's through its column map.
  fiberLengthMuscles_.resize(trials_.size());
  std::vector<StackedFunction::Part> dynamics;
  for (size_t i = 0; i < trials_.size(); ++i) {
    const MuscleRedundancyProblem& problem = *getTrial(static_cast<int>(i)).problem;
    const OcpProblem& trial = problem.getOcp();
    const std::vector<double>& times = problem.getData().times;
    const double duration = trial.getFinalTime() - trial.getInitialTime();
    const std::vector<int>& c = columns_[i];
    auto wrap = [&](std::shared_ptr<const OcpFunction> f, bool endpoint, double scale) {
      return std::make_shared<TrialFunction>(trials_[i].name, std::move(f), c, n, endpoint, scale,
                                             times);
    };
    MUSCO_ASSERT(!trial.getMidpointCorrection() && !trial.hasFreeFinalTime());
    if (trial.getDynamics()) {
      StackedFunction::Part part{nullptr, {}};
      // The dynamics of a problem without shared pointers to them: wrap a non-owning alias.
      std::shared_ptr<const OcpFunction> f(std::shared_ptr<const OcpFunction>{},
                                           trial.getDynamics());
      part.function = wrap(f, false, duration);
      for (int j = 0; j < trial.numStates(); ++j) part.rows.push_back(c[j]);
      dynamics.push_back(std::move(part));
    }
    for (const PathConstraint& g : trial.getPathConstraints()) {
      std::shared_ptr<const OcpFunction> f;
      if (dynamic_cast<const TendonEquilibriumFunction*>(g.function.get()))
        f = std::make_shared<CalibratedTendonEquilibriumFunction>(
            trials_[i].name, problem.getMuscles(), problem.getLayout(), problem.getData(), c,
            parameterColumns, n);
      else
        f = wrap(g.function, false, 1.0);
      ocp_->addPathConstraint(f, g.lower, g.upper, g.atMidpoints);
    }
    for (const CostTerm& cost : trial.getCosts()) {
      if (cost.endpoint)
        ocp_->addEndpointCost(wrap(cost.integrand, true, 1.0), cost.weight);
      else
        ocp_->addCost(wrap(cost.integrand, false, duration), cost.weight);
    }
    for (const EndpointConstraint& v : trial.getEndpointConstraints())
      ocp_->addEndpointConstraint(wrap(v.function, true, 1.0), v.lower, v.upper);
    if (!trials_[i].fiberLengths.empty() && spec.fiberLengthWeight > 0) {
      std::vector<std::string> muscleNames;
      for (const auto& m : problem.getMuscles()) muscleNames.push_back(m.getName());
      std::vector<FiberLengthTarget> targets =
          loadFiberLengthTargets(trials_[i].fiberLengths, muscleNames, times);
      for (const FiberLengthTarget& t : targets) fiberLengthMuscles_[i].push_back(t.muscle);
      auto residual = std::make_shared<FiberLengthResidual>(
          trials_[i].name, problem.getMuscles(), problem.getLayout(), problem.getData(), c,
          parameterColumns, std::move(targets), n);
      const std::vector<double> ones(residual->numOutputs(), 1.0);
      ocp_->addCost(std::make_shared<SquaredResidual>(residual, ones),
                    spec.fiberLengthWeight * duration);
    }
  }
  if (!dynamics.empty())
    ocp_->setDynamics(
        std::make_shared<StackedFunction>("dynamics", ocp_->numStates(), std::move(dynamics)));
  if (!parameters_.empty() && spec.regularization > 0) {
    std::vector<SquaredTerm> terms;
    for (const CalibrationParameter& p : parameters_)
      terms.push_back({p.column, 1.0 / (p.nominal * p.nominal), p.nominal});
    ocp_->addEndpointCost(
        std::make_shared<SumOfSquares>("parameter_regularization", 2 * n, std::move(terms)),
        spec.regularization);
  }
  TranscriptionOptions mesh = getTrial(0).transcriptionOptions;
  mesh.numIntervals = getTrial(0).transcription->getMesh().numIntervals;
  ocp_->setGridTimes(gridTimes(mesh, 0.0, 1.0));
  ocp_->validate();
}

Eigen::MatrixXd CalibrationProblem::calcInitialGuess() const {
  const int points = getTrial(0).problem->getData().numGridPoints();
  Eigen::MatrixXd guess(points, ocp_->numPointVariables());
  for (size_t i = 0; i < trials_.size(); ++i) {
    // The trial's own choice of guess (`initial-guess`), as `musco inverse` would start it.
    const InverseCase& c = getTrial(static_cast<int>(i));
    const Eigen::MatrixXd trial = c.options.initialGuess == "static-optimization"
                                      ? staticOptimizationGuess(*c.problem)
                                      : c.problem->calcInitialGuess();
    for (size_t j = 0; j < columns_[i].size(); ++j) guess.col(columns_[i][j]) = trial.col(j);
  }
  for (const CalibrationParameter& p : parameters_) guess.col(p.column).setConstant(p.nominal);
  return guess;
}

Eigen::MatrixXd CalibrationProblem::extractTrial(const Eigen::MatrixXd& trajectory,
                                                 int trial) const {
  const std::vector<int>& c = columns_[trial];
  Eigen::MatrixXd out(trajectory.rows(), static_cast<int>(c.size()));
  for (size_t j = 0; j < c.size(); ++j) out.col(j) = trajectory.col(c[j]);
  return out;
}

std::vector<double> CalibrationProblem::extractParameters(const Eigen::MatrixXd& trajectory) const {
  std::vector<double> values;
  for (const CalibrationParameter& p : parameters_) values.push_back(trajectory(0, p.column));
  return values;
}

}  // namespace musco

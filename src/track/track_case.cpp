#include "track/track_case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/muscle_redundancy_problem.hpp"
#include "io/model_spec.hpp"
#include "io/table_reader.hpp"
#include "muscle/muscle_output_columns.hpp"
#include "nlp/ipopt_solver.hpp"
#include "solve/solve_guess.hpp"
#include "solve/solve_solution.hpp"

namespace musco {
namespace {

using Guess = KinematicsTrackingOptions::Guess;

/// w_i and w'_i per independent coordinate from the (path, weight) list: a state path of the
/// model, or a coordinate's name for its value.
void resolveWeights(const TrackOptions& o, const InverseCase& c, KinematicsTrackingOptions& t) {
  const std::vector<int>& coordinates = c.problem->getData().coordinateIndices;
  const int n = static_cast<int>(coordinates.size());
  t.valueWeights.assign(n, 1.0);
  t.speedWeights.assign(n, 1.0);
  for (const auto& [name, weight] : o.weights) {
    if (!(weight >= 0) || !std::isfinite(weight))
      throw InputError("--weight", 0,
                       fmt::format("'{}': expected a weight >= 0, got {}", name, weight));
    bool found = false;
    std::string known;
    for (int i = 0; i < n && !found; ++i) {
      const std::string path = coordinatePath(c.spec, coordinates[i]);
      known += (i ? ", " : "") + c.spec.coordinates[coordinates[i]].name;
      if (name == path + "/value" || name == c.spec.coordinates[coordinates[i]].name) {
        t.valueWeights[i] = weight;
        found = true;
      } else if (name == path + "/speed") {
        t.speedWeights[i] = weight;
        found = true;
      }
    }
    if (!found)
      throw InputError("--weight", 0,
                       fmt::format("'{}' is no tracked state: expected "
                                   "/jointset/<joint>/<coordinate>/value or /speed, or the name "
                                   "of one of the tracked coordinates ({})",
                                   name, known));
  }
}

Guess guessKind(const std::string& g) {
  if (g == "bounds") return Guess::Bounds;
  if (g == "reference") return Guess::Reference;
  if (g == "inverse") return Guess::Inverse;
  return Guess::Reference;  // a solution file: its columns replace the reference guess below
}

}  // namespace

TrackCase::TrackCase() = default;
TrackCase::~TrackCase() = default;

std::unique_ptr<TrackCase> prepareTrack(const TrackOptions& o) {
  if (!(o.trackingWeight >= 0) || !std::isfinite(o.trackingWeight))
    throw InputError("--tracking-weight must be a finite weight >= 0");
  if (!(o.controlWeight >= 0) || !std::isfinite(o.controlWeight))
    throw InputError("--control-weight must be a finite weight >= 0");
  if (!(o.activationWeight >= 0) || !std::isfinite(o.activationWeight))
    throw InputError("--minimize-activations must be a finite weight >= 0");
  if (!(o.implicitDerivativeWeight >= 0) || !std::isfinite(o.implicitDerivativeWeight))
    throw InputError("--implicit-derivative-weight must be a finite weight >= 0");
  if (o.hessian != "limited-memory" && o.hessian != "exact" && o.hessian != "exact-analytic")
    throw InputError("--hessian: expected limited-memory, exact or exact-analytic, got '" +
                     o.hessian + "'");
  auto c = std::make_unique<TrackCase>();
  c->options = o;
  c->inverse = prepareInverse(o.problem);
  const InverseCase& ic = *c->inverse;
  c->notes = ic.notes;

  KinematicsTrackingOptions t;
  t.implicit = o.implicit;
  t.costs = KinematicsTrackingOptions::Costs::ControlEffort;
  t.controlWeight = o.controlWeight;
  t.activationWeight = o.activationWeight;
  t.implicitDerivativeWeight = o.implicitDerivativeWeight;
  t.valueWeight = o.trackingWeight;
  t.speedWeight = o.trackSpeeds ? o.trackingWeight : 0.0;
  resolveWeights(o, ic, t);
  t.curvature = o.hessian == "exact-analytic" ? DifferencedCurvature::Omitted
                                              : DifferencedCurvature::Differenced;
  t.guess = guessKind(o.initialGuess);
  InverseSolution inverse;
  if (t.guess == Guess::Inverse) {
    inverse = solveInverse(ic);
    if (inverse.result.success) {
      c->notes.push_back(
          fmt::format("initial guess: the inverse solution ({} iterations, {:.3f} s)",
                      inverse.result.iterations, inverse.solveSeconds));
    } else {
      warning("the inverse solve for the initial guess failed ({}): the reference guess is used",
              inverse.result.statusText);
      t.guess = Guess::Reference;
    }
  }
  c->problem =
      buildKinematicsTracking(ic, t.guess == Guess::Inverse ? &inverse.trajectory : nullptr, t);
  if (o.initialGuess != "bounds" && o.initialGuess != "reference" && o.initialGuess != "inverse") {
    const Table table = readTable(o.initialGuess);
    c->problem.guess =
        calcTableGuess(*c->problem.ocp, c->problem.transcription->gridTimes(), table);
    c->notes.push_back("initial guess: " + o.initialGuess);
  }
  return c;
}

SolveSolution solveTrack(const TrackCase& c, bool progress, IterationCallback onIteration) {
  const auto start = std::chrono::steady_clock::now();
  const InverseOptions& o = c.options.problem;
  IpoptOptions ipopt = ipoptOptionsOf(o);
  ipopt.hessianApproximation = c.options.hessian == "exact-analytic" ? "exact" : c.options.hessian;
  ipopt.progress = progress;
  ipopt.onIteration = std::move(onIteration);
  const Transcription& tr = *c.problem.transcription;
  SolveSolution s;
  s.result = solveWithIpopt(tr, tr.packTrajectory(c.problem.guess), ipopt);
  s.trajectory = tr.unpackTrajectory(s.result.x.data());
  s.times = tr.calcGridTimes(s.result.x.data());
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

Table makeTrackSolutionTable(const TrackCase& c, const SolveSolution& s) {
  return makeSolutionTable(*c.problem.ocp, c.problem.costNames, s, "musco track solution");
}

Table makeTrackOutputsTable(const TrackCase& c, const SolveSolution& s) {
  const MusculoskeletalProblem& d = *c.problem.dynamics;
  const MusculoskeletalModel& m = d.model();
  const int G = static_cast<int>(s.times.size()), M = static_cast<int>(m.muscles.size());
  const int A = static_cast<int>(m.actuators.size()), n = d.numCoordinates();
  constexpr int kPerMuscle = static_cast<int>(kMuscleOutputNames.size());
  Table t;
  t.name = "musco track outputs";
  t.inDegrees = false;
  t.time = s.times;
  for (const DeGrooteFregly2016Muscle& muscle : m.muscles)
    for (const char* o : kMuscleOutputNames)
      t.labels.push_back("/forceset/" + muscle.getName() + "|" + o);
  for (int a = 0; a < A; ++a)
    t.labels.push_back("/forceset/" + m.spec->actuators[m.actuators[a]].name + "|actuation");
  for (int i = 0; i < n; ++i)
    t.labels.push_back(coordinatePath(*m.spec, m.coordinates[i]) + "|tracking_error");
  t.data.resize(G, static_cast<Eigen::Index>(t.labels.size()));
  MultibodyEvaluator e =
      d.makeEvaluator(*c.problem.ocp, MusculoskeletalProblem::Extras(), /*withConstraints=*/false);
  for (int k = 0; k < G; ++k) {
    const Eigen::VectorXd z = s.trajectory.row(k).transpose();
    if (M > 0) e.setState(s.times[k], z.data(), /*withMomentArms=*/false);
    for (int j = 0; j < M; ++j) {
      const MuscleColumns& col = d.muscleColumns(j);
      const bool compliant = col.normTendonForce >= 0;
      const auto values =
          calcMuscleOutputColumns(m.muscles[j], e.muscles()->length(j), e.muscles()->speed(j),
                                  z[col.activation], compliant ? z[col.normTendonForce] : 0,
                                  compliant ? z[col.tendonForceDerivative] : 0, compliant);
      for (int v = 0; v < kPerMuscle; ++v) t.data(k, kPerMuscle * j + v) = values[v];
    }
    for (int a = 0; a < A; ++a)
      t.data(k, kPerMuscle * M + a) =
          z[d.actuatorColumn(a)] * m.spec->actuators[m.actuators[a]].optimalForce;
    for (int i = 0; i < n; ++i)
      t.data(k, kPerMuscle * M + A + i) = z[d.qColumn(i)] - c.problem.referenceValues(k, i);
  }
  return t;
}

std::vector<TrackingError> calcTrackingErrors(const TrackCase& c, const Eigen::MatrixXd& z) {
  const MusculoskeletalProblem& d = *c.problem.dynamics;
  std::vector<TrackingError> errors;
  for (int i = 0; i < d.numCoordinates(); ++i) {
    const CoordinateSpec& coord = c.inverse->spec.coordinates[d.model().coordinates[i]];
    const Eigen::VectorXd e = z.col(d.qColumn(i)) - c.problem.referenceValues.col(i);
    errors.push_back({coord.name, coord.motionType != CoordinateSpec::MotionType::Translational,
                      std::sqrt(e.squaredNorm() / static_cast<double>(e.size())),
                      e.cwiseAbs().maxCoeff()});
  }
  return errors;
}

std::vector<ActuatorEffort> calcActuatorEfforts(const TrackCase& c, const Eigen::MatrixXd& z) {
  const MusculoskeletalProblem& d = *c.problem.dynamics;
  std::vector<ActuatorEffort> efforts;
  for (size_t a = 0; a < d.model().actuators.size(); ++a) {
    const ActuatorSpec& act = c.inverse->spec.actuators[d.model().actuators[a]];
    const Eigen::VectorXd f = act.optimalForce * z.col(d.actuatorColumn(static_cast<int>(a)));
    efforts.push_back({act.name, std::sqrt(f.squaredNorm() / static_cast<double>(f.size())),
                       f.cwiseAbs().maxCoeff()});
  }
  return efforts;
}

}  // namespace musco

// Full forward dynamics of a ForwardProblem with CVODES (forward_simulation.hpp).
#include "verify/forward_simulation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "io/model_spec.hpp"
#include "verify/cvodes_integrator.hpp"
#include "verify/forward_ode.hpp"
#include "verify/grid_interpolation.hpp"

namespace musco {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A producer's bug, not the user's input: the sizes of the description disagree.
void checkSizes(const ForwardProblem& p) {
  const Eigen::Index G = static_cast<Eigen::Index>(p.times.size()), E = p.numCoordinates();
  const Eigen::Index M = static_cast<Eigen::Index>(p.muscles.size());
  const Eigen::Index A = static_cast<Eigen::Index>(p.actuators.size());
  auto is = [](const Eigen::MatrixXd& x, Eigen::Index rows, Eigen::Index cols) {
    return x.rows() == rows && x.cols() == cols;
  };
  const bool ok =
      p.spec && p.model && (M == 0 || p.geometry) && G >= 2 && p.initialQ.size() == E &&
      p.initialU.size() == E && p.coordinateNames.size() == size_t(E) &&
      p.valueNames.size() == size_t(E) &&
      (p.speedNames.empty() || p.speedNames.size() == size_t(E)) && is(p.excitations, G, M) &&
      is(p.actuatorControls, G, A) && is(p.activations, G, M) && is(p.normTendonForces, G, M) &&
      (p.referenceAccelerations.size() == 0 || (p.reference && is(p.referenceAccelerations, G, E)));
  if (!ok)
    throw Error(fmt::format(
        "forward simulation: inconsistent problem ({} grid times, {} coordinates, {} muscles, "
        "{} actuators; controls {} × {} and {} × {})",
        G, E, M, A, p.excitations.rows(), p.excitations.cols(), p.actuatorControls.rows(),
        p.actuatorControls.cols()));
}

/// Why the simulation should stop at grid point k (a value beyond the stop limits), or "".
std::string checkFall(const ForwardReport& r, int k, const ForwardOptions& o) {
  for (int e = 0; e < r.numCoordinates(); ++e) {
    const double limit = r.rotational[e] ? o.stopRotational : o.stopTranslational;
    const double d = std::abs(r.drift(k, e));
    if (limit > 0 && d > limit)
      return r.rotational[e]
                 ? fmt::format(
                       "coordinate '{}' drifted by {:.1f} deg at t = {:.4f} s (limit {:.0f} "
                       "deg): the model fell, integration stopped",
                       r.coordinateNames[e], d * 180 / M_PI, r.times[k], limit * 180 / M_PI)
                 : fmt::format(
                       "coordinate '{}' drifted by {:.1f} cm at t = {:.4f} s (limit {:.0f} "
                       "cm): the model fell, integration stopped",
                       r.coordinateNames[e], d * 100, r.times[k], limit * 100);
  }
  return {};
}

void fillStatistics(ForwardReport& r, const Eigen::VectorXd& threshold) {
  const int G = static_cast<int>(r.times.size()), S = static_cast<int>(r.stateNames.size());
  const int E = r.numCoordinates();
  r.driftEnd = r.drift.row(G - 1).transpose();
  r.driftLast = Eigen::VectorXd::Constant(S, kNaN);
  r.driftRms = Eigen::VectorXd::Constant(S, kNaN);
  r.driftMax = Eigen::VectorXd::Constant(S, kNaN);
  r.driftTimeExceeding.assign(S, kNaN);
  for (int s = 0; s < S; ++s) {
    double sum = 0, worst = 0;
    int count = 0;
    for (int k = 0; k < G; ++k) {
      const double d = r.drift(k, s);
      if (!std::isfinite(d)) continue;  // past a failure or a stop: unknown
      r.driftLast[s] = d;
      sum += d * d;
      worst = std::max(worst, std::abs(d));
      ++count;
      if (std::abs(d) > threshold[s] && std::isnan(r.driftTimeExceeding[s]))
        r.driftTimeExceeding[s] = r.times[k];
    }
    if (count > 0) {
      r.driftRms[s] = std::sqrt(sum / count);
      r.driftMax[s] = worst;
    }
  }
  r.trackingForceRms = Eigen::VectorXd::Zero(E);
  r.trackingForceMax = Eigen::VectorXd::Zero(E);
  for (int e = 0; e < E; ++e) {
    double sumF = 0, worstF = 0;
    int count = 0;
    for (int k = 0; k < G; ++k) {
      if (!std::isfinite(r.drift(k, e))) continue;
      sumF += r.trackingForce(k, e) * r.trackingForce(k, e);
      worstF = std::max(worstF, std::abs(r.trackingForce(k, e)));
      ++count;
    }
    if (count > 0) {
      r.trackingForceRms[e] = std::sqrt(sumF / count);
      r.trackingForceMax[e] = worstF;
    }
  }
}

}  // namespace

ForwardReport simulateForward(const ForwardProblem& p, const ForwardOptions& options) {
  checkSizes(p);
  const int G = static_cast<int>(p.times.size()), E = p.numCoordinates();
  const GridInterpolation grid(p.times, p.scheme);

  ForwardReport r;
  r.times = p.times;
  r.coordinateNames = p.coordinateNames;
  r.track = options.track && p.reference;
  r.trackKp = options.trackKp;
  r.trackKd = options.trackKd;
  // The compared states and where each sits in y (muscle states after ForwardOde is built).
  using Kind = ForwardReport::StateKind;
  auto compare = [&](const std::string& name, Kind kind, int coordinate) {
    r.stateNames.push_back(name);
    r.stateKinds.push_back(kind);
    r.stateCoordinates.push_back(coordinate);
  };
  for (int e = 0; e < E; ++e) compare(p.valueNames[e], Kind::Value, e);
  for (size_t e = 0; e < p.speedNames.size(); ++e) compare(p.speedNames[e], Kind::Speed, int(e));
  struct MuscleState {
    int muscle;
    bool tendon;
  };
  std::vector<MuscleState> muscleStates;  // per compared muscle state, in order
  for (size_t m = 0; m < p.muscles.size(); ++m)
    if (p.muscles[m].activationIsState && !p.muscles[m].activationName.empty()) {
      compare(p.muscles[m].activationName, Kind::Muscle, -1);
      muscleStates.push_back({int(m), false});
    }
  for (size_t m = 0; m < p.muscles.size(); ++m)
    if (p.muscles[m].tendonIsState && !p.muscles[m].tendonForceName.empty()) {
      compare(p.muscles[m].tendonForceName, Kind::Muscle, -1);
      muscleStates.push_back({int(m), true});
    }
  const int S = static_cast<int>(r.stateNames.size());
  const int speeds = static_cast<int>(p.speedNames.size());
  Eigen::VectorXd threshold = Eigen::VectorXd::Constant(S, kNaN);  // NaN: never exceeded
  for (int e = 0; e < E; ++e) {
    const bool rot = p.spec->coordinates[p.coordinates[e]].motionType !=
                     CoordinateSpec::MotionType::Translational;
    r.rotational.push_back(rot);
    threshold[e] = rot ? options.rotationalThreshold : options.translationalThreshold;
  }
  r.drift = Eigen::MatrixXd::Constant(G, S, kNaN);
  r.trackingForce = Eigen::MatrixXd::Zero(G, E);

  ForwardOptions used = options;
  used.track = r.track;
  internal::ForwardOde ode(p, grid, used);
  Eigen::VectorXd y0, qRef, uRef;
  ode.gridState(0, p.initialQ, p.initialU, y0);

  // The forward model against the producer's: at every grid point, on the reference state
  // with the producer's muscle states and controls, M_r (u̇_I − u̇_ref) = Q_I − C_Iᵀ τ_ID is an
  // inverse solution's force-balance residual recomputed through the forward path.
  if (p.referenceAccelerations.size() > 0) {
    r.balanceResidual = Eigen::MatrixXd::Zero(G, E);
    Eigen::VectorXd yk, ydot(ode.numStates());
    for (int k = 0; k < G; ++k) {
      p.reference->calc(p.times[k], qRef, uRef);
      ode.gridState(k, qRef, uRef, yk);
      ode.calcDerivative(p.times[k], yk, ydot);
      r.balanceResidual.row(k) =
          (ode.reducedMass() * (ydot.segment(E, E) - p.referenceAccelerations.row(k).transpose()))
              .transpose();
    }
    r.balanceResidualMax = r.balanceResidual.cwiseAbs().colwise().maxCoeff().transpose();
  }

  const auto start = std::chrono::steady_clock::now();
  auto record = [&](int k, const Eigen::VectorXd& y) {
    for (size_t i = 0; i < muscleStates.size(); ++i) {  // against the producer's grid states
      const auto [m, tendon] = muscleStates[i];
      r.drift(k, E + speeds + Eigen::Index(i)) =
          tendon ? y[ode.tendonIndex(m)] - p.normTendonForces(k, m)
                 : y[ode.activationIndex(m)] - p.activations(k, m);
    }
    if (!p.reference) return;
    p.reference->calc(p.times[k], qRef, uRef);
    r.drift.row(k).head(E) = (y.head(E) - qRef).transpose();
    if (speeds > 0) r.drift.row(k).segment(E, E) = (y.segment(E, E) - uRef).transpose();
    r.trackingForce.row(k) = ode.trackingForce(p.times[k], y).transpose();
  };
  record(0, y0);
  r.reachedTime = p.times.front();
  try {
    CvodesIntegrator cvodes(ode, options.tolerances);
    cvodes.initialize(p.times.front(), y0);
    for (int k = 1; k < G; ++k) {
      const bool ok = cvodes.advanceTo(p.times[k]);
      r.reachedTime = cvodes.getTime();
      if (!ok) {
        r.failure = cvodes.getFailure();
        break;
      }
      record(k, cvodes.getState());
      if (const std::string why = checkFall(r, k, options); !why.empty()) {
        r.stopped = why;
        break;
      }
    }
    r.statistics = cvodes.getStatistics();
  } catch (const std::exception& e) {
    r.failure = e.what();
  }
  r.statistics.finiteDifferenceEvaluations = ode.finiteDifferenceEvaluations();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fillStatistics(r, threshold);
  return r;
}

}  // namespace musco

// Full forward dynamics of a ForwardProblem with CVODES (forward_simulation.hpp).
#include "verify/forward_simulation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "io/model_spec.hpp"
#include "model/actuator_unit_forces.hpp"
#include "model/coordinate_limit_force.hpp"
#include "model/forward_dynamics.hpp"
#include "model/geometry_batch.hpp"
#include "model/simbody_model.hpp"
#include "muscle/degroote_fregly_muscle.hpp"
#include "verify/cvodes_integrator.hpp"
#include "verify/grid_interpolation.hpp"
#include "verify/ode_system.hpp"

namespace musco {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class ForwardOde final : public ExplicitOdeSystem {
 public:
  ForwardOde(const ForwardProblem& p, const GridInterpolation& grid, const ForwardOptions& options)
      : p_(p),
        grid_(grid),
        options_(options),
        dynamics_(*p.model, p.loads, p.coordinates, p.lockedValues),
        gws_(p.geometry ? p.geometry->makeWorkspace() : MuscleGeometry::Workspace{}) {
    const int M = static_cast<int>(p.muscles.size());
    E_ = dynamics_.numIndependent();
    n_ = 2 * E_;
    activationIndex_.assign(M, -1);
    tendonIndex_.assign(M, -1);
    for (int m = 0; m < M; ++m)
      if (p.muscles[m].activationIsState) activationIndex_[m] = n_++;
    for (int m = 0; m < M; ++m)
      if (p.muscles[m].tendonIsState) tendonIndex_[m] = n_++;
    if (p.geometry) {
      lengths_.resize(p.geometry->numMuscles());
      speeds_.resize(p.geometry->numMuscles());
    }
    for (const CoordinateLimitForceSpec& f : p.spec->limitForces)
      if (f.appliesForce) limits_.emplace_back(f, *p.spec);
  }

  int numStates() const override { return n_; }
  const Eigen::MatrixXd& reducedMass() const { return dynamics_.reducedMass(); }
  int activationIndex(int m) const { return activationIndex_[m]; }
  int tendonIndex(int m) const { return tendonIndex_[m]; }
  long finiteDifferenceEvaluations() const { return fdEvaluations_; }

  /// y at grid point k with q_I, u_I given and the producer's muscle states of that row.
  void gridState(int k, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                 Eigen::VectorXd& y) const {
    y.resize(n_);
    y.head(E_) = q;
    y.segment(E_, E_) = u;
    for (size_t m = 0; m < p_.muscles.size(); ++m) {
      if (activationIndex_[m] >= 0) y[activationIndex_[m]] = p_.activations(k, Eigen::Index(m));
      if (tendonIndex_[m] >= 0) y[tendonIndex_[m]] = p_.normTendonForces(k, Eigen::Index(m));
    }
  }

  /// K_P (q_ref − q) + K_D (u_ref − u) at (t, y); zero without tracking.
  Eigen::VectorXd trackingForce(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const {
    if (!options_.track) return Eigen::VectorXd::Zero(E_);
    p_.reference->calc(t, qRef_, uRef_);
    return options_.trackKp * (qRef_ - y.head(E_)) + options_.trackKd * (uRef_ - y.segment(E_, E_));
  }

  bool calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                      Eigen::Ref<Eigen::VectorXd> ydot) const override {
    if (!y.allFinite()) return false;
    dynamics_.setState(t, y.head(E_), y.segment(E_, E_));
    // Moment arms depend on q only: a speed-only perturbation of the Jacobian reuses them.
    if (p_.geometry)
      p_.geometry->calcFrame(dynamics_.kinematics(), gws_, lengths_, speeds_,
                             keepMomentArms_ ? nullptr : &arms_);
    // Actuators (any type: a unit control's generalized force at this state) and the passive
    // CoordinateLimitForces, as in the inverse problem's precompute.
    const BodyKinematics& kin = dynamics_.kinematics();
    calcActuatorUnitForces(*p_.spec, p_.actuators, kin, unitForces_);
    tau_ = Eigen::VectorXd::Zero(p_.model->numCoordinates());
    for (size_t a = 0; a < p_.actuators.size(); ++a)
      tau_ += unitForces_.col(static_cast<Eigen::Index>(a)) *
              grid_.interpolateControl(p_.actuatorControls.col(Eigen::Index(a)), t);
    for (const CoordinateLimitForce& f : limits_) {
      const int k = f.getCoordinate();
      tau_[k] += f.calcGeneralizedForce(kin.coordinateValue(k), kin.coordinateSpeed(k));
    }
    applied_ = dynamics_.projectToIndependent(tau_);
    for (size_t m = 0; m < p_.muscles.size(); ++m) {
      const DeGrooteFregly2016Muscle& muscle = *p_.muscles[m].muscle;
      const int g = p_.muscles[m].geometryIndex;
      const auto [lMT, vMT, e, a, ia, ix] = musclePoint(int(m), t, y, lengths_, speeds_);
      if (ia >= 0) ydot[ia] = muscle.getActivationDynamics().calcDerivative(e, a);
      double force;
      if (ix >= 0) {
        const double x = y[ix];
        force = muscle.calcTendonForce(x);
        ydot[ix] = muscle.calcExplicitTendonDynamics(lMT, vMT, a, x).normTendonForceDerivative;
      } else {
        const RigidTendonForce f = muscle.calcRigidTendonForceCoefficients(lMT, vMT);
        force = f.slope * a + f.offset;
      }
      for (int e2 = 0; e2 < E_; ++e2)
        applied_[e2] += arms_(dynamics_.independentCoordinates()[e2], g) * force;
    }
    if (options_.track) applied_ += trackingForce(t, y);
    ydot.head(E_) = y.segment(E_, E_);
    dynamics_.calcAccelerations(applied_, ydot.segment(E_, E_));
    return ydot.allFinite();
  }

  // Columns of q_I, u_I by forward differences of f (through Simbody and the paths). Columns of
  // the muscle states are exact: at fixed (q, u) a muscle state moves only its own derivatives
  // and, through its tendon force, u̇_I by M_r⁻¹ r_Im ∂F_T/∂(a, x).
  bool calcJacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                    Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    f0_.resize(n_);
    f1_.resize(n_);
    yp_ = y;
    auto perturbed = [&](int j, Eigen::Ref<Eigen::VectorXd> out) {
      yp_[j] = y[j] + step(y[j]);
      const bool ok = calcDerivative(t, yp_, out);
      ++fdEvaluations_;
      yp_[j] = y[j];
      return ok;
    };
    // q columns first, then the unperturbed point (its M_r and moment arms stay cached), then
    // the u columns, which change neither.
    for (int j = 0; j < E_; ++j)
      if (!perturbed(j, jacobian.col(j))) return false;
    if (!calcDerivative(t, y, f0_)) return false;
    ++fdEvaluations_;
    baseLengths_ = lengths_;
    baseSpeeds_ = speeds_;
    for (int j = 0; j < E_; ++j) jacobian.col(j) = (jacobian.col(j) - f0_) / step(y[j]);
    keepMomentArms_ = true;
    bool ok = true;
    for (int j = E_; ok && j < 2 * E_; ++j) {
      ok = perturbed(j, f1_);
      jacobian.col(j) = (f1_ - f0_) / step(y[j]);
    }
    keepMomentArms_ = false;
    if (!ok) return false;
    Eigen::VectorXd arm(E_);
    for (size_t m = 0; m < p_.muscles.size(); ++m) {
      const DeGrooteFregly2016Muscle& muscle = *p_.muscles[m].muscle;
      const int g = p_.muscles[m].geometryIndex;
      const auto [lMT, vMT, e, a, ia, ix] = musclePoint(int(m), t, y, baseLengths_, baseSpeeds_);
      for (int k = 0; k < E_; ++k) arm[k] = arms_(dynamics_.independentCoordinates()[k], g);
      const Eigen::VectorXd response = dynamics_.solveMass(arm);  // ∂u̇_I/∂F_T,m
      if (ia >= 0) {
        double value;
        Eigen::Vector2d gradient;
        Eigen::Matrix2d hessian;
        muscle.getActivationDynamics().calcDerivativeWithPartials(e, a, value, gradient, hessian);
        jacobian(ia, ia) = gradient[1];
      }
      if (ix >= 0) {
        const ExplicitTendonDynamics d = muscle.calcExplicitTendonDynamics(lMT, vMT, a, y[ix]);
        jacobian(ix, ix) = d.partialNormTendonForce;
        if (ia >= 0) jacobian(ix, ia) = d.partialActivation;
        jacobian.col(ix).segment(E_, E_) = response * muscle.getMaxIsometricForce();
      } else if (ia >= 0) {
        const RigidTendonForce f = muscle.calcRigidTendonForceCoefficients(lMT, vMT);
        jacobian.col(ia).segment(E_, E_) = response * f.slope;
      }
    }
    return true;
  }

 private:
  const ForwardProblem& p_;
  const GridInterpolation& grid_;
  const ForwardOptions& options_;
  mutable ForwardDynamics dynamics_;
  mutable MuscleGeometry::Workspace gws_;
  int E_ = 0, n_ = 0;
  std::vector<int> activationIndex_, tendonIndex_;
  mutable Eigen::VectorXd lengths_, speeds_, tau_, applied_, f0_, f1_, yp_, qRef_, uRef_;
  mutable Eigen::MatrixXd arms_, unitForces_;
  std::vector<CoordinateLimitForce> limits_;
  mutable long fdEvaluations_ = 0;
  mutable bool keepMomentArms_ = false;
  mutable Eigen::VectorXd baseLengths_, baseSpeeds_;

  struct MusclePoint {
    double lMT, vMT, excitation, activation;
    int activationIndex, tendonIndex;  ///< in y, −1: none
  };
  /// Muscle m's inputs at (t, y) with these path lengths and speeds (all model muscles).
  MusclePoint musclePoint(int m, double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                          const Eigen::VectorXd& lengths, const Eigen::VectorXd& speeds) const {
    const int g = p_.muscles[m].geometryIndex;
    const double e = grid_.interpolateControl(p_.excitations.col(m), t);
    const int ia = activationIndex_[m];
    return {lengths[g], speeds[g], e, ia >= 0 ? y[ia] : e, ia, tendonIndex_[m]};
  }

  /// Forward-difference increment √ε·max(|y_j|, 1).
  static double step(double yj) {
    return std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(yj), 1.0);
  }
};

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
  ForwardOde ode(p, grid, used);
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

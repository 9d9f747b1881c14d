// Full forward dynamics of an inverse solution with CVODES (forward_simulation.hpp).
#include "verify/forward_simulation.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "model/actuator_unit_forces.hpp"
#include "model/coordinate_limit_force.hpp"
#include "model/forward_dynamics.hpp"
#include "model/geometry_batch.hpp"
#include "model/kinematics_prescription.hpp"
#include "model/simbody_model.hpp"
#include "verify/cvodes_integrator.hpp"
#include "verify/grid_interpolation.hpp"
#include "verify/ode_system.hpp"
#include "verify/statistics_json.hpp"

namespace musco {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class ForwardOde final : public ExplicitOdeSystem {
 public:
  ForwardOde(const InverseCase& c, const Eigen::MatrixXd& Z, const GridInterpolation& grid,
             const ForwardOptions& options, const Eigen::VectorXd& lockedValues)
      : c_(c),
        problem_(*c.problem),
        grid_(grid),
        options_(options),
        dynamics_(*c.model, c.loads.get(), c.problem->getData().coordinateIndices, lockedValues),
        gws_(c.geometry->makeWorkspace()) {
    const MuscleLayout& layout = problem_.getLayout();
    const int M = static_cast<int>(problem_.getMuscles().size());
    E_ = dynamics_.numIndependent();
    n_ = 2 * E_;
    excitation_.resize(M);
    activationIndex_.assign(M, -1);
    tendonIndex_.assign(M, -1);
    for (int m = 0; m < M; ++m) {
      const MuscleColumns& col = layout.muscles[m];
      excitation_[m] = Z.col(col.excitation);
      if (col.activationIsState) activationIndex_[m] = n_++;
    }
    for (int m = 0; m < M; ++m)
      if (layout.muscles[m].normTendonForce >= 0) tendonIndex_[m] = n_++;
    for (size_t a = 0; a < layout.actuatorColumns.size(); ++a)
      actuatorControls_.push_back(Z.col(layout.actuatorColumns[a]));
    lengths_.resize(c.geometry->numMuscles());
    speeds_.resize(c.geometry->numMuscles());
    for (const CoordinateLimitForceSpec& f : c.spec.limitForces)
      if (f.appliesForce) limits_.emplace_back(f, c.spec);
  }

  int numStates() const override { return n_; }
  int numCoordinates() const { return E_; }
  const Eigen::MatrixXd& reducedMass() const { return dynamics_.reducedMass(); }
  int activationIndex(int m) const { return activationIndex_[m]; }
  int tendonIndex(int m) const { return tendonIndex_[m]; }
  long finiteDifferenceEvaluations() const { return fdEvaluations_; }

  void reference(double t, Eigen::VectorXd& qRef, Eigen::VectorXd& uRef) const {
    c_.kinematics->calc(t, q_, u_, udot_);
    qRef.resize(E_);
    uRef.resize(E_);
    for (int e = 0; e < E_; ++e) {
      qRef[e] = q_[dynamics_.independentCoordinates()[e]];
      uRef[e] = u_[dynamics_.independentCoordinates()[e]];
    }
  }

  /// K_P (q_ref − q) + K_D (u_ref − u) at (t, y); zero without tracking.
  Eigen::VectorXd trackingForce(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const {
    if (!options_.track) return Eigen::VectorXd::Zero(E_);
    reference(t, qRef_, uRef_);
    return options_.trackKp * (qRef_ - y.head(E_)) + options_.trackKd * (uRef_ - y.segment(E_, E_));
  }

  bool calcDerivative(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                      Eigen::Ref<Eigen::VectorXd> ydot) const override {
    if (!y.allFinite()) return false;
    dynamics_.setState(t, y.head(E_), y.segment(E_, E_));
    // Moment arms depend on q only: a speed-only perturbation of the Jacobian reuses them.
    c_.geometry->calcFrame(dynamics_.kinematics(), gws_, lengths_, speeds_,
                           keepMomentArms_ ? nullptr : &arms_);
    const std::vector<DeGrooteFregly2016Muscle>& muscles = problem_.getMuscles();
    const ModelSpec& spec = c_.spec;
    // Actuators (any type: a unit control's generalized force at this state) and the passive
    // CoordinateLimitForces, as in the inverse problem's precompute.
    const BodyKinematics& kin = dynamics_.kinematics();
    calcActuatorUnitForces(spec, c_.actuatorIndices, kin, unitForces_);
    tau_ = Eigen::VectorXd::Zero(c_.model->numCoordinates());
    for (size_t a = 0; a < actuatorControls_.size(); ++a)
      tau_ += unitForces_.col(static_cast<Eigen::Index>(a)) *
              grid_.interpolateControl(actuatorControls_[a], t);
    for (const CoordinateLimitForce& f : limits_) {
      const int k = f.getCoordinate();
      tau_[k] += f.calcGeneralizedForce(kin.coordinateValue(k), kin.coordinateSpeed(k));
    }
    applied_ = dynamics_.projectToIndependent(tau_);
    for (size_t m = 0; m < muscles.size(); ++m) {
      const DeGrooteFregly2016Muscle& muscle = muscles[m];
      const int g = c_.muscleIndices[m];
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
    const std::vector<DeGrooteFregly2016Muscle>& muscles = problem_.getMuscles();
    Eigen::VectorXd arm(E_);
    for (size_t m = 0; m < muscles.size(); ++m) {
      const DeGrooteFregly2016Muscle& muscle = muscles[m];
      const int g = c_.muscleIndices[m];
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
  const InverseCase& c_;
  const MuscleRedundancyProblem& problem_;
  const GridInterpolation& grid_;
  const ForwardOptions& options_;
  mutable ForwardDynamics dynamics_;
  mutable MuscleGeometry::Workspace gws_;
  int E_ = 0, n_ = 0;
  std::vector<Eigen::VectorXd> excitation_, actuatorControls_;
  std::vector<int> activationIndex_, tendonIndex_;
  mutable Eigen::VectorXd lengths_, speeds_, tau_, applied_, f0_, f1_, yp_, q_, u_, udot_, qRef_,
      uRef_;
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
    const int g = c_.muscleIndices[m];
    const double e = grid_.interpolateControl(excitation_[m], t);
    const int ia = activationIndex_[m];
    return {lengths[g], speeds[g], e, ia >= 0 ? y[ia] : e, ia, tendonIndex_[m]};
  }

  /// Forward-difference increment √ε·max(|y_j|, 1).
  static double step(double yj) {
    return std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(std::abs(yj), 1.0);
  }
};

/// Why the simulation should stop at grid point k (a coordinate beyond the stop limits), or "".
std::string checkFall(const ForwardReport& r, int k, const ForwardOptions& o) {
  for (size_t e = 0; e < r.coordinateNames.size(); ++e) {
    const double limit = r.rotational[e] ? o.stopRotational : o.stopTranslational;
    const double d = std::abs(r.drift(k, int(e)));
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
  const int G = static_cast<int>(r.times.size()), E = static_cast<int>(r.coordinateNames.size());
  r.driftEnd = r.drift.row(G - 1).transpose();
  r.driftLast = Eigen::VectorXd::Constant(E, kNaN);
  r.driftRms = Eigen::VectorXd::Constant(E, kNaN);
  r.driftMax = Eigen::VectorXd::Constant(E, kNaN);
  r.driftTimeExceeding.assign(E, kNaN);
  r.trackingForceRms = Eigen::VectorXd::Zero(E);
  r.trackingForceMax = Eigen::VectorXd::Zero(E);
  for (int e = 0; e < E; ++e) {
    double sum = 0, sumF = 0, worst = 0, worstF = 0;
    int count = 0;
    for (int k = 0; k < G; ++k) {
      const double d = r.drift(k, e);
      if (!std::isfinite(d)) continue;  // past a failure or a stop: unknown
      r.driftLast[e] = d;
      sum += d * d;
      worst = std::max(worst, std::abs(d));
      sumF += r.trackingForce(k, e) * r.trackingForce(k, e);
      worstF = std::max(worstF, std::abs(r.trackingForce(k, e)));
      ++count;
      if (std::abs(d) > threshold[e] && std::isnan(r.driftTimeExceeding[e]))
        r.driftTimeExceeding[e] = r.times[k];
    }
    if (count > 0) {
      r.driftRms[e] = std::sqrt(sum / count);
      r.driftMax[e] = worst;
      r.trackingForceRms[e] = std::sqrt(sumF / count);
      r.trackingForceMax[e] = worstF;
    }
  }
}

}  // namespace

ForwardReport simulateForward(const InverseCase& c, const Eigen::MatrixXd& Z,
                              const ForwardOptions& options) {
  const MuscleRedundancyProblem& problem = *c.problem;
  const MuscleRedundancyData& d = problem.getData();
  const int G = d.numGridPoints(), E = d.numCoordinates();
  if (Z.rows() != G || Z.cols() != problem.getLayout().numPointVariables())
    throw Error(
        fmt::format("forward simulation: the trajectory is {} × {}, the problem needs {} × {}",
                    Z.rows(), Z.cols(), G, problem.getLayout().numPointVariables()));
  const GridInterpolation grid(d.times, c.transcriptionOptions.scheme);

  ForwardReport r;
  r.times = d.times;
  r.coordinateNames = d.coordinateNames;
  r.track = options.track;
  r.trackKp = options.trackKp;
  r.trackKd = options.trackKd;
  Eigen::VectorXd threshold(E);
  for (int e = 0; e < E; ++e) {
    const bool rot = c.spec.coordinates[d.coordinateIndices[e]].motionType !=
                     CoordinateSpec::MotionType::Translational;
    r.rotational.push_back(rot);
    threshold[e] = rot ? options.rotationalThreshold : options.translationalThreshold;
  }
  r.drift = Eigen::MatrixXd::Constant(G, E, kNaN);
  r.trackingForce = Eigen::MatrixXd::Zero(G, E);

  Eigen::VectorXd q, u, udot;
  c.kinematics->calc(d.times.front(), q, u, udot);
  ForwardOde ode(c, Z, grid, options, q);
  Eigen::VectorXd y0(ode.numStates()), qRef, uRef;
  ode.reference(d.times.front(), qRef, uRef);
  y0.head(E) = qRef;
  y0.segment(E, E) = uRef;
  for (size_t m = 0; m < problem.getMuscles().size(); ++m) {
    const MuscleColumns& col = problem.getLayout().muscles[m];
    if (ode.activationIndex(m) >= 0) y0[ode.activationIndex(m)] = Z(0, col.activation);
    if (ode.tendonIndex(m) >= 0) y0[ode.tendonIndex(m)] = Z(0, col.normTendonForce);
  }

  // The forward model against the inverse one: at every grid point, on the prescribed state
  // with the solution's muscle states and controls, M_r (u̇_I − u̇_ref) = Q_I − C_Iᵀ τ_ID is the
  // solution's force-balance residual recomputed through the forward path.
  r.balanceResidual = Eigen::MatrixXd::Zero(G, E);
  {
    Eigen::VectorXd yk = y0, ydot(ode.numStates()), udotRef;
    for (int k = 0; k < G; ++k) {
      c.kinematics->calc(d.times[k], q, u, udot);
      for (int e = 0; e < E; ++e) {
        yk[e] = q[d.coordinateIndices[e]];
        yk[E + e] = u[d.coordinateIndices[e]];
      }
      for (size_t m = 0; m < problem.getMuscles().size(); ++m) {
        const MuscleColumns& col = problem.getLayout().muscles[m];
        if (ode.activationIndex(m) >= 0) yk[ode.activationIndex(m)] = Z(k, col.activation);
        if (ode.tendonIndex(m) >= 0) yk[ode.tendonIndex(m)] = Z(k, col.normTendonForce);
      }
      udotRef.resize(E);
      for (int e = 0; e < E; ++e) udotRef[e] = udot[d.coordinateIndices[e]];
      ode.calcDerivative(d.times[k], yk, ydot);
      r.balanceResidual.row(k) = (ode.reducedMass() * (ydot.segment(E, E) - udotRef)).transpose();
    }
  }
  r.balanceResidualMax = r.balanceResidual.cwiseAbs().colwise().maxCoeff().transpose();

  const auto start = std::chrono::steady_clock::now();
  auto record = [&](int k, const Eigen::VectorXd& y) {
    ode.reference(d.times[k], qRef, uRef);
    r.drift.row(k) = (y.head(E) - qRef).transpose();
    r.trackingForce.row(k) = ode.trackingForce(d.times[k], y).transpose();
  };
  record(0, y0);
  r.reachedTime = d.times.front();
  try {
    CvodesIntegrator cvodes(ode, options.tolerances);
    cvodes.initialize(d.times.front(), y0);
    for (int k = 1; k < G; ++k) {
      const bool ok = cvodes.advanceTo(d.times[k]);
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

namespace {

using Json = nlohmann::ordered_json;

Json perCoordinate(const ForwardReport& r, const Eigen::VectorXd& v) {
  Json out = Json::object();
  for (int e = 0; e < v.size(); ++e)
    out[r.coordinateNames[e]] = std::isfinite(v[e]) ? Json(v[e]) : Json(nullptr);
  return out;
}

Json forwardJson(const ForwardReport& r);

}  // namespace

std::string toJson(const ForwardReport& r, int indent) { return forwardJson(r).dump(indent); }

std::string addForwardJson(const std::string& verifyJson, const ForwardReport& report, int indent) {
  Json j = Json::parse(verifyJson);
  j["forward"] = forwardJson(report);
  return j.dump(indent);
}

namespace {
Json forwardJson(const ForwardReport& r) {
  Json j;
  j["succeeded"] = r.succeeded();
  j["failure"] = r.failure.empty() ? Json(nullptr) : Json(r.failure);
  j["stopped"] = r.stopped.empty() ? Json(nullptr) : Json(r.stopped);
  j["reached_time"] = r.reachedTime;
  j["balance_residual_max"] = perCoordinate(r, r.balanceResidualMax);
  j["drift_end"] = perCoordinate(r, r.driftEnd);
  j["drift_at_reached_time"] = perCoordinate(r, r.driftLast);
  Json exceeding = Json::object();
  for (size_t e = 0; e < r.coordinateNames.size(); ++e)
    exceeding[r.coordinateNames[e]] =
        std::isnan(r.driftTimeExceeding[e]) ? Json(nullptr) : Json(r.driftTimeExceeding[e]);
  j["drift_time_exceeding_threshold"] = exceeding;
  j["drift_rms"] = perCoordinate(r, r.driftRms);
  j["drift_max"] = perCoordinate(r, r.driftMax);
  j["track_gains"] = r.track ? Json{{"kp", r.trackKp}, {"kd", r.trackKd}} : Json(nullptr);
  if (r.track) {
    j["tracking_force_rms"] = perCoordinate(r, r.trackingForceRms);
    j["tracking_force_max"] = perCoordinate(r, r.trackingForceMax);
  }
  j["statistics"] = internal::statisticsJson(r.statistics);
  j["seconds"] = r.seconds;
  return j;
}
}  // namespace

std::string formatSummary(const ForwardReport& r) {
  std::ostringstream out;
  out << fmt::format(
      "forward simulation (CVODES, {} steps, {:.2f} s){}: {}\n", r.statistics.steps, r.seconds,
      r.track ? fmt::format(", tracking KP {} KD {}", r.trackKp, r.trackKd) : "",
      r.reachedEnd()  ? std::string("reached the end")
      : r.succeeded() ? fmt::format("stopped at t = {:.4f} (the model fell)", r.reachedTime)
                      : fmt::format("FAILED at t = {:.4f}", r.reachedTime));
  for (size_t e = 0; e < r.coordinateNames.size(); ++e) {
    const double scale = r.rotational[e] ? 180.0 / M_PI : 100.0;
    const char* unit = r.rotational[e] ? "deg" : "cm";
    out << fmt::format("  {:<22} drift {} {:>9.3f} {} rms {:>8.3f} max {:>8.3f}",
                       r.coordinateNames[e], r.reachedEnd() ? "at end " : "at stop",
                       r.driftLast[e] * scale, unit, r.driftRms[e] * scale, r.driftMax[e] * scale);
    if (std::isnan(r.driftTimeExceeding[e]))
      out << " | within threshold";
    else
      out << fmt::format(" | exceeds {} at t = {:.3f}", r.rotational[e] ? "1 deg" : "1 cm",
                         r.driftTimeExceeding[e]);
    if (r.track)
      out << fmt::format(" | PD force rms {:.3g} max {:.3g}", r.trackingForceRms[e],
                         r.trackingForceMax[e]);
    out << "\n";
  }
  if (r.balanceResidualMax.size() > 0)
    out << fmt::format(
        "  forward model vs force balance at the grid points: max residual {:.2e} "
        "(N·m or N)\n",
        r.balanceResidualMax.maxCoeff());
  if (!r.stopped.empty()) out << "  stopped: " << r.stopped << "\n";
  if (!r.failure.empty()) out << "  failure: " << r.failure << "\n";
  return out.str();
}

}  // namespace musco

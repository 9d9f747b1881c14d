#include "verify/muscle_replay.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "verify/cvodes_integrator.hpp"
#include "verify/idas_integrator.hpp"
#include "verify/muscle_replay_systems.hpp"

namespace musco {
namespace {

void checkTrajectory(const MuscleRedundancyProblem& problem, const Eigen::MatrixXd& Z) {
  const int G = problem.getData().numGridPoints(), nz = problem.getLayout().numPointVariables();
  if (Z.rows() != G || Z.cols() != nz)
    throw Error(fmt::format("replay: the trajectory is {} × {}, the problem needs {} × {}",
                            Z.rows(), Z.cols(), G, nz));
}

double rigidNormTendonForce(const DeGrooteFregly2016Muscle& muscle, double lMT, double vMT,
                            double a) {
  const RigidTendonForce f = muscle.calcRigidTendonForceCoefficients(lMT, vMT);
  return (f.slope * a + f.offset) / muscle.getMaxIsometricForce();
}

// Normalized tendon force of rigid tendons from the activation column, every finite row.
void fillRigidTendonForces(const MuscleRedundancyProblem& problem, MuscleStates& s) {
  const MuscleRedundancyData& d = problem.getData();
  for (int m = 0; m < d.numMuscles(); ++m) {
    const DeGrooteFregly2016Muscle& muscle = problem.getMuscles()[m];
    if (!muscle.isTendonRigid()) continue;
    for (int k = 0; k < d.numGridPoints(); ++k)
      s.normTendonForce(k, m) = std::isfinite(s.activation(k, m))
                                    ? rigidNormTendonForce(muscle, d.muscleLengths(k, m),
                                                           d.muscleSpeeds(k, m), s.activation(k, m))
                                    : std::numeric_limits<double>::quiet_NaN();
  }
}

template <class Integrator>
void sample(Integrator& integrator, const internal::MuscleReplayInputs& in,
            const std::vector<double>& times, int m, MuscleStates& s, std::string& failure) {
  const int ia = in.activationIndex(), ix = in.tendonIndex();
  for (int k = 1; k < static_cast<int>(times.size()); ++k) {
    if (!integrator.advanceTo(times[k])) {
      failure = integrator.getFailure();
      for (int j = k; j < static_cast<int>(times.size()); ++j) {
        if (ia >= 0) s.activation(j, m) = std::numeric_limits<double>::quiet_NaN();
        if (ix >= 0) s.normTendonForce(j, m) = std::numeric_limits<double>::quiet_NaN();
      }
      return;
    }
    if (ia >= 0) s.activation(k, m) = integrator.getState()[ia];
    if (ix >= 0) s.normTendonForce(k, m) = integrator.getState()[ix];
  }
}

}  // namespace

const char* toString(ReplayIntegrator integrator) {
  return integrator == ReplayIntegrator::Cvodes ? "cvodes" : "idas";
}

MuscleStates extractMuscleStates(const MuscleRedundancyProblem& problem, const Eigen::MatrixXd& Z) {
  checkTrajectory(problem, Z);
  const int G = static_cast<int>(Z.rows()), M = problem.getData().numMuscles();
  MuscleStates s{Eigen::MatrixXd(G, M), Eigen::MatrixXd::Zero(G, M)};
  for (int m = 0; m < M; ++m) {
    const MuscleColumns& c = problem.getLayout().muscles[m];
    s.activation.col(m) = Z.col(c.activation);
    if (c.normTendonForce >= 0) s.normTendonForce.col(m) = Z.col(c.normTendonForce);
  }
  fillRigidTendonForces(problem, s);
  return s;
}

MuscleReplay replayMuscles(const MuscleRedundancyProblem& problem, const Eigen::MatrixXd& Z,
                           Scheme scheme, ReplayIntegrator integrator,
                           const IntegratorTolerances& tolerances) {
  checkTrajectory(problem, Z);
  const MuscleRedundancyData& d = problem.getData();
  const GridInterpolation grid(d.times, scheme);
  const int M = d.numMuscles();
  MuscleReplay out;
  out.integrator = integrator;
  // Row 0 and every a = e column are the solution's own values; the rest is overwritten.
  out.states = extractMuscleStates(problem, Z);
  out.statistics.resize(M);
  out.failures.resize(M);
  for (int m = 0; m < M; ++m) {
    const MuscleColumns& c = problem.getLayout().muscles[m];
    internal::MuscleReplayInputs in{&problem.getMuscles()[m], &grid,
                                    Z.col(c.excitation),      d.muscleLengths.col(m),
                                    d.muscleSpeeds.col(m),    c.activationIsState,
                                    c.normTendonForce >= 0};
    in.speedSlopes = internal::calcThreePointSlopes(d.times, in.speeds);
    const int n = in.numStates();
    if (n == 0) continue;
    Eigen::VectorXd y0(n);
    if (in.hasActivationState) y0[in.activationIndex()] = Z(0, c.activation);
    if (in.hasTendonState) y0[in.tendonIndex()] = Z(0, c.normTendonForce);
    try {
      if (integrator == ReplayIntegrator::Cvodes) {
        internal::MuscleReplayOde ode(in);
        CvodesIntegrator cvodes(ode, tolerances);
        cvodes.initialize(d.times.front(), y0);
        sample(cvodes, in, d.times, m, out.states, out.failures[m]);
        out.statistics[m] = cvodes.getStatistics();
      } else {
        internal::MuscleReplayDae dae(in);
        const double zeta0 = in.hasTendonState ? Z(0, c.tendonForceDerivative) : 0.0;
        IdasIntegrator idas(dae, tolerances);
        const double r0 = idas.initialize(d.times.front(), y0,
                                          dae.calcConsistentDerivative(d.times.front(), y0, zeta0));
        out.worstInitialResidual = std::max(out.worstInitialResidual, r0);
        sample(idas, in, d.times, m, out.states, out.failures[m]);
        out.statistics[m] = idas.getStatistics();
      }
    } catch (const std::exception& e) {
      out.failures[m] = e.what();
      for (int k = 1; k < d.numGridPoints(); ++k) {
        if (in.hasActivationState) out.states.activation(k, m) = std::nan("");
        if (in.hasTendonState) out.states.normTendonForce(k, m) = std::nan("");
      }
    }
    if (!out.failures[m].empty())
      out.failures[m] =
          fmt::format("muscle '{}': {}", problem.getMuscles()[m].getName(), out.failures[m]);
    out.total += out.statistics[m];
  }
  fillRigidTendonForces(problem, out.states);
  return out;
}

}  // namespace musco

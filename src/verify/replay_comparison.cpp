#include "verify/replay_comparison.hpp"

#include <fmt/format.h>

#include <cmath>

#include "common/error.hpp"

namespace musco {
namespace {

// RMS and max of |u − v| over the rows where both are finite.
struct Accumulator {
  double sumSquares = 0, max = 0;
  long count = 0;
  void add(double u, double v) {
    if (!std::isfinite(u) || !std::isfinite(v)) return;
    const double e = std::abs(u - v);
    sumSquares += e * e;
    max = std::max(max, e);
    ++count;
  }
  double rms() const { return count ? std::sqrt(sumSquares / count) : std::nan(""); }
  double maximum() const { return count ? max : std::nan(""); }
};

}  // namespace

ReplayComparison compareMuscleStates(const MuscleStates& s, const MuscleStates& r) {
  if (s.activation.rows() != r.activation.rows() || s.activation.cols() != r.activation.cols() ||
      s.normTendonForce.rows() != r.normTendonForce.rows() ||
      s.normTendonForce.cols() != r.normTendonForce.cols() ||
      s.activation.rows() != s.normTendonForce.rows() ||
      s.activation.cols() != s.normTendonForce.cols())
    throw Error(fmt::format("replay comparison: states are {} × {}, the reference {} × {}",
                            s.activation.rows(), s.activation.cols(), r.activation.rows(),
                            r.activation.cols()));
  const int G = static_cast<int>(s.activation.rows()), M = static_cast<int>(s.activation.cols());
  ReplayComparison out;
  out.muscles.resize(M);
  Accumulator allA, allX;
  for (int m = 0; m < M; ++m) {
    Accumulator a, x;
    for (int k = 0; k < G; ++k) {
      a.add(s.activation(k, m), r.activation(k, m));
      x.add(s.normTendonForce(k, m), r.normTendonForce(k, m));
      allA.add(s.activation(k, m), r.activation(k, m));
      allX.add(s.normTendonForce(k, m), r.normTendonForce(k, m));
    }
    out.muscles[m] = {a.rms(), a.maximum(), x.rms(), x.maximum()};
  }
  out.overall = {allA.rms(), allA.maximum(), allX.rms(), allX.maximum()};
  return out;
}

Eigen::VectorXd calcJointMomentRms(const MuscleRedundancyProblem& problem, const Eigen::MatrixXd& Z,
                                   const MuscleStates& states) {
  const MuscleRedundancyData& d = problem.getData();
  const int G = d.numGridPoints(), E = d.numCoordinates(), M = d.numMuscles();
  if (Z.rows() != G || states.normTendonForce.rows() != G || states.normTendonForce.cols() != M)
    throw Error("joint moments: the trajectory or the states do not match the problem's grid");
  const std::vector<int>& actuators = problem.getLayout().actuatorColumns;
  Eigen::VectorXd forces(M), controls(static_cast<int>(actuators.size()));
  Eigen::VectorXd sumSquares = Eigen::VectorXd::Zero(E);
  for (int k = 0; k < G; ++k) {
    for (int m = 0; m < M; ++m)
      forces[m] = problem.getMuscles()[m].getMaxIsometricForce() * states.normTendonForce(k, m);
    for (int a = 0; a < controls.size(); ++a) controls[a] = Z(k, actuators[a]);
    Eigen::VectorXd error = d.momentArms[k] * forces - d.netForces.row(k).transpose();
    if (controls.size() > 0) error += d.actuatorGains[k] * controls;
    sumSquares += error.cwiseAbs2();
  }
  return (sumSquares / G).cwiseSqrt();
}

Eigen::VectorXd calcNetForceRms(const MuscleRedundancyData& d) {
  return (d.netForces.cwiseAbs2().colwise().sum().transpose() / d.numGridPoints()).cwiseSqrt();
}

Eigen::VectorXd calcMuscleMomentScale(const MuscleRedundancyProblem& problem) {
  const MuscleRedundancyData& d = problem.getData();
  const auto& muscles = problem.getMuscles();
  Eigen::VectorXd fmax(d.numMuscles());
  for (int m = 0; m < d.numMuscles(); ++m) fmax[m] = muscles[m].getMaxIsometricForce();
  Eigen::VectorXd sumSquares = Eigen::VectorXd::Zero(d.numCoordinates());
  for (int k = 0; k < d.numGridPoints(); ++k)
    sumSquares += (d.momentArms[k].cwiseAbs() * fmax).cwiseAbs2();
  return (sumSquares / d.numGridPoints()).cwiseSqrt();
}

}  // namespace musco

#pragma once
// A small muscle redundancy problem built in code: one hinge, three muscles (two compliant,
// one rigid, one of them pennated and damped) and a reserve, with smooth synthetic kinematics.
#include <cmath>
#include <vector>

#include "inverse/muscle_redundancy_problem.hpp"
#include "transcription/mesh.hpp"

namespace musco::testing {

inline DeGrooteFregly2016Parameters syntheticMuscle(const std::string& name, bool rigid,
                                                    double pennation, double damping) {
  DeGrooteFregly2016Parameters p;
  p.name = name;
  p.maxIsometricForce = 800;
  p.optimalFiberLength = 0.1;
  p.tendonSlackLength = 0.2;
  p.pennationAngleAtOptimal = pennation;
  p.fiberDamping = damping;
  p.ignoreTendonCompliance = rigid;
  p.tendonDynamicsMode = TendonDynamicsMode::Implicit;
  return p;
}

struct SyntheticCase {
  std::vector<DeGrooteFregly2016Muscle> muscles;
  std::vector<ActuatorControl> actuators;
  MuscleRedundancyData data;
};

/// Moment arms (m) about the hinge: two flexors, one extensor; τ_net(t) = 15 + 10 sin(2πt).
inline SyntheticCase syntheticCase(const TranscriptionOptions& options, double t0 = 0.0,
                                   double t1 = 0.5) {
  SyntheticCase c;
  c.muscles.emplace_back(syntheticMuscle("flexor_a", false, 0.0, 0.0));
  c.muscles.emplace_back(syntheticMuscle("flexor_b", false, 0.25, 0.01));
  c.muscles.emplace_back(syntheticMuscle("extensor", true, 0.1, 0.0));
  c.actuators.push_back({"reserve_hinge", -INFINITY, INFINITY, 1.0});
  const double r[3] = {0.04, 0.03, -0.035};
  MuscleRedundancyData& d = c.data;
  d.times = gridTimes(options, t0, t1);
  d.coordinateNames = {"hinge"};
  d.coordinateIndices = {0};
  const int G = d.numGridPoints();
  d.netForces.resize(G, 1);
  d.muscleLengths.resize(G, 3);
  d.muscleSpeeds.resize(G, 3);
  for (int k = 0; k < G; ++k) {
    const double t = d.times[k];
    const double angle = 0.3 * std::sin(2 * M_PI * t), speed = 0.6 * M_PI * std::cos(2 * M_PI * t);
    d.netForces(k, 0) = 15 + 10 * std::sin(2 * M_PI * t);
    Eigen::MatrixXd arms(1, 3), gains(1, 1);
    for (int m = 0; m < 3; ++m) {
      // lMT decreases as the angle grows for a positive moment arm (r = −∂lMT/∂q).
      d.muscleLengths(k, m) = 0.3 - r[m] * angle;
      d.muscleSpeeds(k, m) = -r[m] * speed;
      arms(0, m) = r[m];
    }
    gains(0, 0) = 1.0;  // reserve of optimal force 1
    d.momentArms.push_back(arms);
    d.actuatorGains.push_back(gains);
  }
  return c;
}

}  // namespace musco::testing

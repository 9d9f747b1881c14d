// simulateForward on a ForwardProblem filled in by hand, with no inverse or solve case behind it
// (verify/forward_problem.hpp: any producer only has to fill the description). Known answer: a
// point-mass pendulum without gravity driven by a constant CoordinateActuator control x turns
// at α = F x / (m l²), so θ(t) = θ0 + u0 t + α t²/2 exactly; the drift from that reference is
// the integrator's error alone.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "../model/simbody_test_models.hpp"
#include "common/error.hpp"
#include "model/simbody_model.hpp"
#include "verify/forward_simulation.hpp"

namespace musco {
namespace {

constexpr double kMass = 2.0, kLength = 0.5, kOptimalForce = 3.0, kControl = 0.4;
constexpr double kTheta0 = 0.1, kSpeed0 = -0.2;
constexpr double kAlpha = kOptimalForce * kControl / (kMass * kLength * kLength);

class ConstantAcceleration final : public ForwardReference {
 public:
  void calc(double t, Eigen::VectorXd& q, Eigen::VectorXd& u) const override {
    q = Eigen::VectorXd::Constant(1, kTheta0 + kSpeed0 * t + 0.5 * kAlpha * t * t);
    u = Eigen::VectorXd::Constant(1, kSpeed0 + kAlpha * t);
  }
};

struct Pendulum {
  ModelSpec spec;
  std::unique_ptr<SimbodyModel> model;

  Pendulum() : spec(test::pendulum(kMass, kLength, 0.0, false)) {
    ActuatorSpec a;
    a.name = "tau";
    a.optimalForce = kOptimalForce;
    a.coordinate = 0;
    spec.actuators.push_back(a);
    model = std::make_unique<SimbodyModel>(spec);
  }

  ForwardProblem problem() const {
    ForwardProblem p;
    p.spec = &spec;
    p.model = model.get();
    p.coordinates = {0};
    p.lockedValues = Eigen::VectorXd::Zero(1);
    p.coordinateNames = {"/jointset/pin/theta"};
    p.valueNames = {"/jointset/pin/theta/value"};
    p.speedNames = {"/jointset/pin/theta/speed"};
    p.initialQ = Eigen::VectorXd::Constant(1, kTheta0);
    p.initialU = Eigen::VectorXd::Constant(1, kSpeed0);
    p.actuators = {0};
    p.scheme = Scheme::HermiteSimpson;
    for (int k = 0; k <= 20; ++k) p.times.push_back(0.05 * k);  // 10 intervals with midpoints
    const Eigen::Index G = static_cast<Eigen::Index>(p.times.size());
    p.actuatorControls = Eigen::MatrixXd::Constant(G, 1, kControl);
    p.excitations.resize(G, 0);
    p.activations.resize(G, 0);
    p.normTendonForces.resize(G, 0);
    p.reference = std::make_shared<ConstantAcceleration>();
    return p;
  }
};

TEST(ForwardProblem, ConstantTorqueOnAPendulumWithoutGravityIsUniformlyAccelerated) {
  const Pendulum pendulum;
  const ForwardReport r = simulateForward(pendulum.problem());
  ASSERT_TRUE(r.reachedEnd()) << r.failure << r.stopped;
  ASSERT_EQ(r.stateNames.size(), 2u);  // the value, then the speed
  EXPECT_EQ(r.stateNames[1], "/jointset/pin/theta/speed");
  EXPECT_EQ(r.balanceResidualMax.size(), 0);  // no reference accelerations given
  std::cout << "uniform acceleration " << kAlpha << " rad/s²: worst drift " << r.driftMax[0]
            << " rad, " << r.driftMax[1] << " rad/s over " << r.statistics.steps << " steps\n";
  EXPECT_LT(r.driftMax[0], 1e-6);  // rtol 1e-6 of ForwardOptions' defaults
  EXPECT_LT(r.driftMax[1], 1e-6);
  EXPECT_TRUE(std::isnan(r.driftTimeExceeding[1]));  // speeds have no threshold
}

TEST(ForwardProblem, WithoutAReferenceNothingIsComparedAndInconsistentSizesThrow) {
  const Pendulum pendulum;
  ForwardProblem p = pendulum.problem();
  p.reference.reset();
  ForwardOptions tracking;
  tracking.track = true;  // no reference to track: ignored
  tracking.trackKp = 10;
  const ForwardReport r = simulateForward(p, tracking);
  EXPECT_TRUE(r.reachedEnd());
  EXPECT_FALSE(r.track);
  EXPECT_TRUE(std::isnan(r.driftMax[0]));

  p.actuatorControls.resize(3, 1);  // not one row per grid time
  EXPECT_THROW(simulateForward(p), Error);
}

}  // namespace
}  // namespace musco

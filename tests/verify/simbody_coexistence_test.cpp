// platform.md trap 2: Simbody's libSimTKmath bundles an old SUNDIALS under the same C names as
// the SUNDIALS in libmusco_verify.so. This test integrates a Simbody pendulum with
// RungeKuttaMersonIntegrator and with CPodesIntegrator (the bundled old CVODE), runs CVODES
// replays through libmusco_verify.so in the same process, then CPodes again: both SUNDIALS
// copies must work and give their known answers.
//
// It needs Simbody's headers and SimTKsimbody on test_verify's link line (tests/CMakeLists.txt):
// the include is unconditional so that losing them is a build error, never a test that
// compiles to nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "Simbody.h"
#include "solved_synthetic.hpp"
#include "verify/verify_report.hpp"

namespace musco::testing {
namespace {

// A 1 kg point mass on a 1 m massless rod released from 0.5 rad; returns (angle, energy drift).
std::pair<double, double> swingPendulum(bool cpodes) {
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  Force::Gravity gravity(forces, matter, -YAxis, 9.81);
  const Body::Rigid body(MassProperties(1.0, Vec3(0), UnitInertia(0)));
  MobilizedBody::Pin pendulum(matter.Ground(), Transform(), body, Transform(Vec3(0, 1, 0)));
  State state = system.realizeTopology();
  pendulum.setOneQ(state, 0, 0.5);
  system.realize(state, Stage::Dynamics);
  const double energy0 = system.calcEnergy(state);
  std::unique_ptr<Integrator> integrator;
  if (cpodes)
    integrator = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
  else
    integrator = std::make_unique<RungeKuttaMersonIntegrator>(system);
  integrator->setAccuracy(1e-9);
  TimeStepper stepper(system, *integrator);
  stepper.initialize(state);
  stepper.stepTo(2.0);
  const State& s = integrator->getState();
  system.realize(s, Stage::Dynamics);
  return {pendulum.getOneQ(s, 0), std::abs(system.calcEnergy(s) - energy0)};
}

TEST(SimbodyCoexistence, CPodesAndCvodesRunInOneProcess) {
  const auto rk = swingPendulum(false), cp = swingPendulum(true);
  std::cout << "pendulum angle at 2 s: RK-Merson " << rk.first << " (energy drift " << rk.second
            << "), CPodes " << cp.first << " (energy drift " << cp.second << ")\n";
  EXPECT_NEAR(rk.first, cp.first, 1e-5);
  EXPECT_LT(cp.second, 1e-4);

  const SolvedSynthetic s = solveSynthetic(meshOptions(Scheme::HermiteSimpson, 20));
  const VerifyReport r = verifySolution(*s.problem, s.trajectory, s.options);
  std::cout << formatSummary(r);
  EXPECT_TRUE(r.cvodes.succeeded());
  EXPECT_TRUE(r.idas.succeeded());
  EXPECT_LT(r.cvodesErrors.overall.tendonForceRms, 1e-3);
  EXPECT_LT(r.cvodesIdasDifference.overall.tendonForceMax, 1e-5);

  const auto again = swingPendulum(true);
  EXPECT_EQ(again.first, cp.first);  // CPodes unaffected by CVODES having run
}

}  // namespace
}  // namespace musco::testing

// musco inverse against OpenSim Moco's own solutions of the same problems.
// - The rajagopal18 preset (examples/rajagopal18_inverse.toml) against Moco's regression solution
//   std_testMocoInverse_subject_18musc_solution.sto (66 iterations, objective 0.876367), by
//   Moco's criterion (signal/trajectory_rms.hpp; Moco's test accepts < 1e-2): states
//   (activations and normalised tendon forces) and controls (excitations and actuators).
//   Issue #11's acceptance: ≤ 2e-3 each, objective within 0.1 % of 0.876367, at the preset's own
//   tolerances (1e-4). Moco reproduces itself to 2.1e-4 (states) / 4.4e-4 (controls).
// - The rajagopal80 study as Moco's 4.4.1 example runs it (no filter; reserves of 1 by Moco's
//   rule, so the pelvis has only the model's tau_pelvis_* residuals): Moco's objective 7805.70.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

#include "example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "inverse/solution_tables.hpp"
#include "io/table_reader.hpp"
#include "signal/trajectory_rms.hpp"

namespace musco {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

SampledTrajectory sample(const Table& t, const std::vector<std::string>& labels) {
  SampledTrajectory s{t.time, Eigen::MatrixXd(t.numRows(), labels.size()), t.sourceFile};
  for (size_t c = 0; c < labels.size(); ++c) s.values.col(c) = t.column(labels[c]);
  return s;
}

TEST(MocoReference, Rajagopal18PresetReproducesMocosSolution) {
  const std::unique_ptr<InverseCase> c = prepareInverse(test::rajagopal18Preset());
  const InverseSolution s = solveInverse(*c);
  ASSERT_TRUE(s.result.success) << s.result.statusText;
  const Table ours = makeSolutionTable(*c, s);
  const Table moco = readTable(test::sourceFile(
      "data/rajagopal18/reference/std_testMocoInverse_subject_18musc_solution.sto"));

  std::vector<std::string> states, controls;
  for (const std::string& label : moco.labels) {
    if (endsWith(label, "/activation") || endsWith(label, "/normalized_tendon_force"))
      states.push_back(label);
    else if (label.rfind("/forceset/", 0) == 0 && label.find('/', 10) == std::string::npos)
      controls.push_back(label);
  }
  ASSERT_EQ(states.size(), 28u);    // 18 activations + 10 compliant tendons
  ASSERT_EQ(controls.size(), 33u);  // 18 excitations + 15 actuators
  const double stateRms = calcMocoTrajectoryRms(sample(ours, states), sample(moco, states));
  const double controlRms = calcMocoTrajectoryRms(sample(ours, controls), sample(moco, controls));
  const double mocoObjective = 0.876367;
  const double relative = (s.result.objective - mocoObjective) / mocoObjective;
  std::printf(
      "rajagopal18 preset vs Moco: states RMS %.3g, controls RMS %.3g (Moco's test: < 1e-2); "
      "objective %.7f vs Moco %.6f (%+.2e relative), %d iterations\n",
      stateRms, controlRms, s.result.objective, mocoObjective, relative, s.result.iterations);
  // Measured 2026-12-20: states 2.74e-4, controls 7.57e-4 (issue: ≤ 2e-3; Moco against itself
  // 2.1e-4 / 4.4e-4), objective +2.5e-5 relative (issue: 0.1 %). Pinned at the README's
  // figures (2.7e-4, 7.6e-4) within 3 %.
  EXPECT_NEAR(stateRms, 2.74e-4, 0.03 * 2.74e-4);
  EXPECT_NEAR(controlRms, 7.57e-4, 0.03 * 7.57e-4);
  EXPECT_LT(std::abs(relative), 5e-5);
}

TEST(MocoReference, Rajagopal80StudyMatchesMocosObjective) {
  InverseOptions o = test::rajagopal80Study();
  o.filterHz = -1;  // Moco's 4.4.1 example does not filter
  const std::unique_ptr<InverseCase> c = prepareInverse(o);
  const InverseSolution s = solveInverse(*c);
  ASSERT_TRUE(s.result.success) << s.result.statusText;
  // The pelvis keeps the model's residual actuators and gets no reserves (Moco's rule).
  int reserves = 0;
  for (const ActuatorControl& a : c->problem->getActuators()) {
    if (a.name.rfind("reserve_", 0) == 0) {
      ++reserves;
      EXPECT_EQ(a.name.find("pelvis"), std::string::npos) << a.name;
    }
  }
  EXPECT_EQ(reserves, 10);
  const double mocoObjective = 7805.70;
  const double relative = (s.result.objective - mocoObjective) / mocoObjective;
  std::printf(
      "rajagopal80 study (no filter): objective %.4f vs Moco %.2f (%+.2e relative), %d "
      "iterations, %d reserves\n",
      s.result.objective, mocoObjective, relative, s.result.iterations, reserves);
  EXPECT_LT(std::abs(relative), 3e-6);  // issue: 0.1 %; measured −1.9e-6 (Moco prints 6 digits)
}

}  // namespace
}  // namespace musco

namespace musco {
namespace {

// The README's figures for what the automatic objective scaling (nlp/ipopt_solver.hpp) mends:
// without it (--objective-scaling 1) Ipopt stops on a barrier problem whose objective exceeds
// the optimum by 3.0 % on the rajagopal18 preset, 1.5 % on the gait cycle and 1.2e-4 on the
// rajagopal80 study; with it by 6.3e-5, 5.8e-5 and 1.8e-6 (optimum: the same problem at 1e-8).
// (Measured with the inverse's starting barrier 0.01; with Ipopt's 0.1 the unscaled excesses
// were 0.8 %, 2.6 % and 2e-4, the scaled ones 6.3e-5, 5.8e-5 and 3e-6.)
TEST(MocoReference, ObjectiveScalingBoundsTheRelativeObjectiveError) {
  struct Case {
    const char* name;
    InverseOptions options;
    double unscaled, scaled;  // measured relative excess
  };
  const Case cases[] = {{"rajagopal18 preset", test::rajagopal18Preset(), 3.0e-2, 6.3e-5},
                        {"gait10dof18musc cycle", test::gait10dof18muscCycle(), 1.53e-2, 5.8e-5},
                        {"rajagopal80 study", test::rajagopal80Study(), 1.23e-4, 1.84e-6}};
  for (const Case& c : cases) {
    auto objective = [&](std::optional<double> scaling, double tolerance) {
      InverseOptions o = c.options;
      o.objectiveScaling = scaling;
      if (tolerance > 0) o.tolerance = o.constraintTolerance = tolerance;
      const std::unique_ptr<InverseCase> ic = prepareInverse(o);
      const InverseSolution s = solveInverse(*ic);
      EXPECT_TRUE(s.result.success) << c.name;
      return s.result.objective;
    };
    const double optimum = objective(std::nullopt, 1e-8);
    const double unscaled = (objective(1.0, 0) - optimum) / optimum;
    const double scaled = (objective(std::nullopt, 0) - optimum) / optimum;
    std::printf("%-22s relative excess over the 1e-8 optimum: unscaled %.2e, scaled %.2e\n", c.name,
                unscaled, scaled);
    EXPECT_NEAR(unscaled, c.unscaled, 0.1 * c.unscaled) << c.name;
    EXPECT_NEAR(scaled, c.scaled, 0.2 * c.scaled) << c.name;
  }
}

}  // namespace
}  // namespace musco

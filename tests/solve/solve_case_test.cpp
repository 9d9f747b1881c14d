// prepareSolve (solve/solve_case.hpp) without solving: Moco's default bounds where the problem
// file is silent, the [bounds] entries where it is not, the bounds guess, and the goals' terms.
#include "solve/solve_case.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "solve/problem_file.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::TempDir;

std::unique_ptr<SolveCase> prepare(const TempDir& dir, const std::string& text) {
  return prepareSolve(readProblemFile(dir.write("p.toml", text)));
}

TEST(SolveCase, MocosDefaultBoundsWhereTheFileIsSilent) {
  TempDir dir;
  // No [bounds]: value within the coordinate's <range> (-10 10), speed within Moco's
  // default_speed_bounds [-50, 50], the control within the actuator's [min_control, max_control].
  const auto c = prepare(dir, "[model]\nfile = \"" + test::pendulumModel() +
                                  "\"\n[time]\nfinal = 1\n[goals.e]\ntype = \"control-effort\"\n");
  const auto& states = c->ocp->getVariables(VariableKind::State);
  const auto& controls = c->ocp->getVariables(VariableKind::Control);
  ASSERT_EQ(states.size(), 2u);
  ASSERT_EQ(controls.size(), 1u);
  EXPECT_EQ(states[0].name, "/jointset/pin/theta/value");
  EXPECT_EQ(states[0].bounds.lower, -10);
  EXPECT_EQ(states[0].bounds.upper, 10);
  EXPECT_EQ(states[1].bounds.lower, -50);
  EXPECT_EQ(states[1].bounds.upper, 50);
  EXPECT_EQ(controls[0].bounds.lower, -1);
  EXPECT_EQ(controls[0].bounds.upper, 1);
  EXPECT_FALSE(states[0].initial);
  // Default mesh: 0.02 s intervals, Hermite–Simpson.
  EXPECT_EQ(c->transcription->getMesh().numIntervals, 50);
  EXPECT_EQ(c->transcription->getScheme(), Scheme::HermiteSimpson);
  // Bounds guess: midpoints (0 for all three here).
  EXPECT_EQ(c->guess.cwiseAbs().maxCoeff(), 0.0);
}

TEST(SolveCase, FileBoundsReplaceTheDefaultsAndShapeTheGuess) {
  TempDir dir;
  // Goals keep the file's order (toml++ itself sorts keys): "t" before "effort" here.
  const auto c = prepare(dir, test::swingUpProblem("final = 2",
                                                   "[goals.t]\ntype = \"final-time\"\nweight = 3\n"
                                                   "[goals.effort]\ntype = \"control-effort\"\n"));
  const auto& theta = c->ocp->getVariables(VariableKind::State)[0];
  ASSERT_TRUE(theta.initial && theta.final);
  EXPECT_EQ(theta.initial->lower, 0);
  EXPECT_EQ(theta.final->upper, M_PI);
  // θ fixed at both ends: the straight line 0 → π at the grid times; ω fixed 0 → 0: zero.
  const std::vector<double>& t = c->transcription->gridTimes();
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(c->guess(k, 0), M_PI * t[k] / 2.0, 1e-15);
  EXPECT_EQ(c->guess.col(1).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(c->costNames, (std::vector<std::string>{"t", "effort"}));
  EXPECT_EQ(c->ocp->getCosts()[0].weight, 3.0);
}

TEST(SolveCase, MusclesAreStatesAndControlsWithMocosNamesAndBounds) {
  TempDir dir;
  // gait10dof18musc: 18 Thelen muscles with compliant tendons, as DeGrooteFregly2016 muscles
  // (tendon = "model"): activation and normalized tendon force states, an excitation control
  // and the implicit tendon-force derivative per muscle; `tendon = "rigid"` drops the last two.
  const std::string model = test::sourcePath("models/gait10dof18musc/gait10dof18musc.osim");
  for (const char* tendon : {"model", "rigid"}) {
    const auto c = prepare(dir, "[model]\nfile = \"" + model + "\"\ntendon = \"" + tendon +
                                    "\"\n[time]\nfinal = 0.1\n[goals.e]\ntype = "
                                    "\"control-effort\"\n");
    const bool compliant = std::string(tendon) == "model";
    const auto& states = c->ocp->getVariables(VariableKind::State);
    const auto& controls = c->ocp->getVariables(VariableKind::Control);
    const auto& algebraic = c->ocp->getVariables(VariableKind::Algebraic);
    const size_t n = c->model->coordinates.size();
    ASSERT_EQ(c->model->muscles.size(), 18u);
    ASSERT_EQ(states.size(), 2 * n + 18 * (compliant ? 2 : 1));
    EXPECT_EQ(states[2 * n].name, "/forceset/" + c->model->muscles[0].getName() + "/activation");
    EXPECT_EQ(states[2 * n].bounds.lower, c->model->muscles[0].getMinControl());
    if (compliant) {
      EXPECT_EQ(states[2 * n + 18].name,
                "/forceset/" + c->model->muscles[0].getName() + "/normalized_tendon_force");
      EXPECT_EQ(states[2 * n + 18].bounds.upper, 5.0);
    }
    EXPECT_EQ(controls.back().name, "/forceset/" + c->model->muscles[17].getName());
    ASSERT_EQ(algebraic.size(), compliant ? 18u : 0u);
    if (compliant) EXPECT_EQ(algebraic[0].bounds.lower, -1000.0);
    // Dynamics: q̇, u̇ and the muscles' rows; the equilibrium constraint per compliant tendon.
    EXPECT_EQ(c->ocp->getDynamics()->numOutputs(), static_cast<int>(states.size()));
    ASSERT_EQ(c->ocp->getPathConstraints().size(), compliant ? 1u : 0u);
    if (compliant) EXPECT_EQ(c->ocp->getPathConstraints()[0].function->numOutputs(), 18);
  }
}

}  // namespace
}  // namespace musco

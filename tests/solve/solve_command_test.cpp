// `musco solve` end to end: the pendulum swing-up problem file against the same problem built
// by hand through the library (identical objective), a free final time, a state-tracking goal,
// a previous solution as the initial guess, and the bundled example.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dynamics/multibody_explicit_dynamics.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "io/table_writer.hpp"
#include "model/simbody_model.hpp"
#include "nlp/ipopt_solver.hpp"
#include "ocp/ocp_problem.hpp"
#include "ocp/sum_of_squares.hpp"
#include "solve_test_util.hpp"
#include "transcription/transcription.hpp"

namespace musco {
namespace {

using test::MuscoRun;
using test::runMusco;
using test::swingUpProblem;
using test::TempDir;

double headerNumber(const Table& t, const std::string& key) {
  return std::stod(t.metadataValue(key).value_or("nan"));
}

/// Solves each problem text with `musco solve` (files p<i>.toml, s<i>.sto in `dir`); the
/// solutions, or fewer when one fails (with the failure reported).
std::vector<Table> solveAll(const TempDir& dir, const std::vector<std::string>& problems) {
  std::vector<Table> solutions;
  for (size_t i = 0; i < problems.size(); ++i) {
    const std::string sol = dir.file("s" + std::to_string(i) + ".sto");
    const MuscoRun run =
        runMusco("solve " + dir.write("p" + std::to_string(i) + ".toml", problems[i]) +
                 " --output " + sol + " --quiet");
    EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
    if (run.exitCode != 0) break;
    solutions.push_back(readTable(sol));
  }
  return solutions;
}

/// The swing-up built by hand, as tests/dynamics builds it: z = [θ, ω | τ].
SolveResult solveByHand(const SimbodyModel& model) {
  const ModelSpec& spec = model.spec();
  OcpProblem p(0.0, 2.0);
  p.addState({"/jointset/pin/theta/value", {-10, 10}, Bounds::fixed(0), Bounds::fixed(M_PI), 0});
  p.addState({"/jointset/pin/theta/speed", {-50, 50}, Bounds::fixed(0), Bounds::fixed(0), 0});
  p.addControl({"/forceset/tau", {-1, 1}, {}, {}, 0});
  p.setDynamics(std::make_shared<MultibodyExplicitDynamics>(
      model, std::vector<int>{0}, Eigen::VectorXd::Zero(1), 3, MultibodyColumns{{0}, {1}},
      std::vector<CoordinateActuation>{{0, spec.actuators[0].optimalForce, 2}}));
  p.addCost(std::make_shared<SumOfSquares>("effort", 3, std::vector<SquaredTerm>{{2, 1.0, 0.0}}));
  TranscriptionOptions o;
  o.scheme = Scheme::HermiteSimpson;
  o.numIntervals = 30;
  const auto tr = createTranscription(p, o);
  Eigen::MatrixXd guess = Eigen::MatrixXd::Zero(61, 3);  // θ on the straight line 0 → π
  for (int k = 0; k < 61; ++k) guess(k, 0) = M_PI * k / 60.0;
  IpoptOptions ipopt;
  ipopt.tolerance = 1e-6;
  ipopt.constraintTolerance = 1e-8;
  ipopt.hessianApproximation = "exact";
  ipopt.progress = false;
  return solveWithIpopt(*tr, tr->packTrajectory(guess), ipopt);
}

TEST(SolveCommand, PendulumSwingUpEqualsTheProblemBuiltByHand) {
  TempDir dir;
  const std::string problem = dir.write("swing_up.toml", swingUpProblem());
  const std::string solution = dir.file("sol.sto");
  const MuscoRun run = runMusco("solve " + problem + " --output " + solution + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("Solve_Succeeded"), std::string::npos);
  EXPECT_NE(run.out.find("objective_effort"), std::string::npos);

  const Table sol = readTable(solution);
  EXPECT_EQ(sol.numRows(), 61);
  EXPECT_EQ(sol.labels, (std::vector<std::string>{"/jointset/pin/theta/value",
                                                  "/jointset/pin/theta/speed", "/forceset/tau"}));
  for (const char* key : {"num_states", "num_controls", "num_multipliers", "num_derivatives",
                          "num_parameters", "success", "status", "objective", "num_iterations",
                          "solver_duration", "objective_effort", "final_time"})
    EXPECT_TRUE(sol.metadataValue(key)) << key;
  EXPECT_EQ(sol.metadataValue("num_states").value_or(""), "2");
  EXPECT_EQ(sol.metadataValue("success").value_or(""), "true");
  EXPECT_DOUBLE_EQ(sol.time.back(), 2.0);
  EXPECT_NEAR(sol.column("/jointset/pin/theta/value")[60], M_PI, 1e-8);

  const SimbodyModel model(readOsim(test::pendulumModel()));
  const SolveResult byHand = solveByHand(model);
  ASSERT_TRUE(byHand.success) << byHand.statusText;
  const double objective = headerNumber(sol, "objective");
  std::printf(
      "swing-up: musco solve objective %.12f (%d iterations) vs by hand %.12f (%d): |Δ| %.1e\n",
      objective, static_cast<int>(headerNumber(sol, "num_iterations")), byHand.objective,
      byHand.iterations, std::abs(objective - byHand.objective));
  // The same NLP from the same guess: the same iterates (the file prints 17 digits).
  EXPECT_NEAR(objective, byHand.objective, 1e-12 * byHand.objective);
  EXPECT_EQ(static_cast<int>(headerNumber(sol, "num_iterations")), byHand.iterations);
  EXPECT_NEAR(objective, 0.06647526352, 1e-10);  // the README's figure
}

TEST(SolveCommand, FreeFinalTimeStretchesTheGridAndAgreesWithTheFixedTimeProblem) {
  TempDir dir;
  const std::string goals =
      "[goals.effort]\ntype = \"control-effort\"\n\n[goals.time]\ntype = \"final-time\"\n"
      "weight = 0.1\n";
  const std::string problem =
      dir.write("free.toml", swingUpProblem("final = [0.5, 4]\nfinal-guess = 2", goals));
  const MuscoRun run =
      runMusco("solve " + problem + " --output " + dir.file("free.sto") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  const Table free = readTable(dir.file("free.sto"));
  const double tf = free.time.back();
  EXPECT_DOUBLE_EQ(headerNumber(free, "final_time"), tf);
  EXPECT_NEAR(headerNumber(free, "objective_time"), 0.1 * tf, 1e-9);
  EXPECT_GT(tf, 0.5);
  EXPECT_LT(tf, 4.0);
  for (int k = 0; k < free.numRows(); ++k) EXPECT_NEAR(free.time[k], tf * k / 60.0, 1e-12);

  // At the solved t_f, the fixed-time problem has the same effort optimum.
  char fixed[64];
  std::snprintf(fixed, sizeof fixed, "final = %.17g", tf);
  const std::string again = dir.write("fixed.toml", swingUpProblem(fixed));
  const MuscoRun run2 =
      runMusco("solve " + again + " --output " + dir.file("fixed.sto") + " --quiet");
  ASSERT_EQ(run2.exitCode, 0) << run2.out << run2.err;
  const Table fixedSol = readTable(dir.file("fixed.sto"));
  const double effortFree = headerNumber(free, "objective_effort");
  const double effortFixed = headerNumber(fixedSol, "objective_effort");
  const double dz = (free.data - fixedSol.data).cwiseAbs().maxCoeff();
  std::printf(
      "free final time: t_f = %.9f s, effort %.9f; fixed at that t_f: effort %.9f, "
      "max |Δz| %.2e\n",
      tf, effortFree, effortFixed, dz);
  EXPECT_NEAR(effortFree, effortFixed, 1e-6 * effortFixed);
  EXPECT_LT(dz, 1e-4);
  EXPECT_NEAR(tf, 1.0862, 1e-4);  // measured 1.086178067 s

  // That solution as the guess of the free problem: its duration is the guess of t_f.
  const std::string warm = swingUpProblem("final = [0.5, 4]\nfinal-guess = 2", goals) +
                           "\n[initial-guess]\nfile = \"" + dir.file("free.sto") + "\"\n";
  const std::vector<Table> again2 = solveAll(dir, {warm});
  ASSERT_EQ(again2.size(), 1u);
  EXPECT_NEAR(again2[0].time.back(), tf, 1e-6);
  EXPECT_LT(headerNumber(again2[0], "num_iterations"), headerNumber(free, "num_iterations"));
}

// [dynamics] mode = "implicit": accelerations as variables (written as derivative columns) and
// the multibody residual at every grid point; the same optimum as explicit mode.
TEST(SolveCommand, ImplicitModeAgreesWithExplicit) {
  TempDir dir;
  const std::vector<Table> solutions =
      solveAll(dir, {swingUpProblem(), swingUpProblem() + "\n[dynamics]\nmode = \"implicit\"\n"});
  ASSERT_EQ(solutions.size(), 2u);
  const Table &e = solutions[0], &i = solutions[1];
  ASSERT_TRUE(i.findColumn("/jointset/pin/theta/accel"));
  EXPECT_EQ(headerNumber(i, "num_derivatives"), 1.0);
  double worst = 0;
  for (const std::string label : {"/jointset/pin/theta/value", "/jointset/pin/theta/speed"})
    worst = std::max(worst, (e.column(label) - i.column(label)).cwiseAbs().maxCoeff());
  const double a = headerNumber(e, "objective"), b = headerNumber(i, "objective");
  std::printf("swing-up explicit vs implicit: objective %.12f vs %.12f, max |Δ state| %.2e\n", a, b,
              worst);
  // Measured: objectives 1.4e-9 apart (relative), states 2.9e-8 (README; ×3 here).
  EXPECT_NEAR(b, a, 4.2e-9 * a);
  EXPECT_LT(worst, 8.7e-8);
}

// The pendulum without its actuator, given a reserve of the same optimal force and bound
// (model.reserves, model.reserve-bound): the same problem, so the same optimum.
TEST(SolveCommand, AReserveActuatorReplacesTheModelsOwn) {
  TempDir dir;
  std::string osim = test::slurp(test::pendulumModel());
  const size_t begin = osim.find("<ForceSet"), end = osim.find("</ForceSet>") + 11;
  osim.replace(begin, end - begin, "");
  const std::string model = dir.write("bare_pendulum.osim", osim);
  std::string text = swingUpProblem();
  text.replace(text.find(test::pendulumModel()), test::pendulumModel().size(), model);
  text.replace(text.find("\n\n[transcription]"), 2, "\nreserves = 10\nreserve-bound = 1\n\n");
  text.replace(text.find("\"/forceset/tau\" = { bounds = [-1, 1] }"), 38, "");
  const std::vector<Table> solutions = solveAll(dir, {swingUpProblem(), text});
  ASSERT_EQ(solutions.size(), 2u);
  EXPECT_TRUE(solutions[1].findColumn("/forceset/reserve_jointset_pin_theta"));
  const double a = headerNumber(solutions[0], "objective"),
               b = headerNumber(solutions[1], "objective");
  std::printf("reserve instead of the model's actuator: objective %.12f vs %.12f\n", b, a);
  EXPECT_NEAR(b, a, 1e-12 * a);
}

TEST(SolveCommand, FinalTimeAsAnEndpointConstraintFixesIt) {
  TempDir dir;
  const std::string goals =
      "[goals.effort]\ntype = \"control-effort\"\n\n[goals.duration]\ntype = \"final-time\"\n"
      "mode = \"endpoint-constraint\"\nbounds = [1.5, 1.5]\n";
  const MuscoRun run = runMusco(
      "solve " + dir.write("c.toml", swingUpProblem("final = [0.5, 4]\nfinal-guess = 1.5", goals)) +
      " --output " + dir.file("c.sto") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const MuscoRun fixed = runMusco("solve " + dir.write("f.toml", swingUpProblem("final = 1.5")) +
                                  " --output " + dir.file("f.sto") + " --quiet");
  ASSERT_EQ(fixed.exitCode, 0) << fixed.out << fixed.err;
  const Table c = readTable(dir.file("c.sto")), f = readTable(dir.file("f.sto"));
  EXPECT_NEAR(c.time.back(), 1.5, 1e-8);
  EXPECT_FALSE(c.metadataValue("objective_duration"));  // a constraint, not a cost term
  // From the same guess (t_f = 1.5) the same optimum. (From final-guess 2.25 Ipopt finds another
  // local optimum of the swing-up, 0.10184 against 0.11943; warm-started from it the
  // fixed-time problem finds it too.)
  EXPECT_NEAR(headerNumber(c, "objective"), headerNumber(f, "objective"),
              1e-6 * headerNumber(f, "objective"));
  const MuscoRun other =
      runMusco("solve " + dir.write("o.toml", swingUpProblem("final = [0.5, 4]", goals)) +
               " --output " + dir.file("o.sto") + " --quiet");
  ASSERT_EQ(other.exitCode, 0) << other.out << other.err;
  const Table o = readTable(dir.file("o.sto"));
  std::printf("swing-up in 1.5 s: objective %.9f from t_f guess 1.5, %.9f from 2.25\n",
              headerNumber(c, "objective"), headerNumber(o, "objective"));
  EXPECT_NEAR(o.time.back(), 1.5, 1e-8);
  EXPECT_NEAR(headerNumber(o, "objective"), 0.101836, 1e-5);  // measured 0.1018361482
  EXPECT_NEAR(headerNumber(c, "objective"), 0.119431, 1e-5);  // measured 0.1194310506
}

TEST(SolveCommand, LimitedMemoryHessianAndTrapezoidalReachTheirOptima) {
  TempDir dir;
  // The default Hessian (limited-memory) against the exact one; trapezoidal against
  // Hermite–Simpson (a different discretisation: close, not equal).
  std::string limited = swingUpProblem();
  limited.replace(limited.find("hessian = \"exact\""), 17, "hessian = \"limited-memory\"");
  std::string trapezoidal = swingUpProblem();
  trapezoidal.replace(trapezoidal.find("\"hermite-simpson\""), 17, "\"trapezoidal\"");
  double objective[3];
  int iterations[3];
  const std::string problems[3] = {swingUpProblem(), limited, trapezoidal};
  const std::vector<Table> solutions = solveAll(dir, {problems, problems + 3});
  ASSERT_EQ(solutions.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    objective[i] = headerNumber(solutions[i], "objective");
    iterations[i] = static_cast<int>(headerNumber(solutions[i], "num_iterations"));
  }
  EXPECT_EQ(solutions[2].numRows(), 31);
  std::printf(
      "swing-up objective: exact Hessian %.9f (%d iterations), limited-memory %.9f (%d), "
      "trapezoidal %.9f (%d)\n",
      objective[0], iterations[0], objective[1], iterations[1], objective[2], iterations[2]);
  EXPECT_NEAR(objective[1], objective[0], 1e-4 * objective[0]);
  EXPECT_NEAR(objective[2], objective[0], 0.05 * objective[0]);
}

TEST(SolveCommand, StateTrackingReproducesItsReferenceAndAPreviousSolutionIsAGuess) {
  TempDir dir;
  const MuscoRun reference = runMusco("solve " + dir.write("ref.toml", swingUpProblem()) +
                                      " --output " + dir.file("ref.sto") + " --quiet");
  ASSERT_EQ(reference.exitCode, 0) << reference.out << reference.err;
  const Table ref = readTable(dir.file("ref.sto"));

  // Track θ only (its bare name as the column label, in degrees) with free end values; the
  // table's other column is no state: refused, unless allow-unused-columns.
  Table degrees;
  degrees.time = ref.time;
  degrees.labels = {"other", "theta"};
  degrees.inDegrees = true;
  degrees.data.resize(ref.numRows(), 2);
  degrees.data.col(0).setConstant(7.0);
  degrees.data.col(1) = ref.data.col(0) * (180.0 / M_PI);
  writeTable(dir.file("theta_deg.sto"), degrees);
  const std::string tracking =
      "[goals.effort]\ntype = \"control-effort\"\nweight = 0.001\n\n[goals.track]\n"
      "type = \"state-tracking\"\nreference = \"" +
      dir.file("theta_deg.sto") + "\"\nweight = 100\nweights = { theta = 2 }\n";
  const MuscoRun refused =
      runMusco("solve " + dir.write("refused.toml", swingUpProblem("final = 2", tracking)) +
               " --output " + dir.file("refused.sto") + " --quiet");
  EXPECT_EQ(refused.exitCode, 2) << refused.out << refused.err;
  EXPECT_NE(refused.err.find("column 'other'"), std::string::npos) << refused.err;
  std::string problem = swingUpProblem("final = 2", tracking + "allow-unused-columns = true\n");
  const MuscoRun run = runMusco("solve " + dir.write("track.toml", problem) + " --output " +
                                dir.file("track.sto") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const Table track = readTable(dir.file("track.sto"));
  const double worst =
      (track.column("/jointset/pin/theta/value") - ref.column("/jointset/pin/theta/value"))
          .cwiseAbs()
          .maxCoeff();
  std::printf(
      "state tracking of the swing-up's θ (weight 200 vs effort 0.001): max |Δθ| %.2e rad\n",
      worst);
  EXPECT_LT(worst, 1e-3);

  // The reference solution as the guess: converged from the start.
  const std::string guessed =
      swingUpProblem() + "\n[initial-guess]\nfile = \"" + dir.file("ref.sto") + "\"\n";
  const MuscoRun warm = runMusco("solve " + dir.write("warm.toml", guessed) + " --output " +
                                 dir.file("warm.sto") + " --quiet");
  ASSERT_EQ(warm.exitCode, 0) << warm.out << warm.err;
  const Table w = readTable(dir.file("warm.sto"));
  std::printf("previous solution as guess: %g iterations (cold start %g)\n",
              headerNumber(w, "num_iterations"), headerNumber(ref, "num_iterations"));
  EXPECT_LT(headerNumber(w, "num_iterations"), headerNumber(ref, "num_iterations"));
  EXPECT_NEAR(headerNumber(w, "objective"), headerNumber(ref, "objective"),
              1e-6 * headerNumber(ref, "objective"));
}

// A second actuator on θ from an actuators file: with two equal actuators the least-effort split
// is x1 = x2 = x/2, so the optimum is exactly half the one-actuator optimum (whose |τ| ≤ 0.3
// stays inside the bounds); weights w1 = 1, w2 = 3 split x 3:1 and give 3/4 of it.
TEST(SolveCommand, ActuatorsFileAndPerControlWeightsSplitTheEffortAsTheyMust) {
  TempDir dir;
  const std::string forceSet = dir.write(
      "tau2.xml",
      "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n<OpenSimDocument Version=\"40000\">\n"
      "<ForceSet name=\"extra\"><objects><CoordinateActuator name=\"tau2\">"
      "<coordinate>theta</coordinate><optimal_force>10</optimal_force><min_control>-1"
      "</min_control><max_control>1</max_control></CoordinateActuator></objects></ForceSet>\n"
      "</OpenSimDocument>\n");
  auto withActuators = [&](const std::string& goals) {
    std::string text = swingUpProblem("final = 2", goals);
    const std::string model = "\n\n[transcription]";
    text.replace(text.find(model), model.size(), "\nactuators = \"" + forceSet + "\"" + model);
    return text;
  };
  double objective[3];
  const std::string problems[3] = {
      swingUpProblem(), withActuators("[goals.effort]\ntype = \"control-effort\"\n"),
      withActuators(
          "[goals.effort]\ntype = \"control-effort\"\nweights = { \"/forceset/tau2\" = 3 }\n")};
  const std::vector<Table> solutions = solveAll(dir, {problems, problems + 3});
  ASSERT_EQ(solutions.size(), 3u);
  for (int i = 0; i < 3; ++i) objective[i] = headerNumber(solutions[i], "objective");
  for (int i = 1; i < 3; ++i) {
    EXPECT_TRUE(solutions[i].findColumn("/forceset/tau2"));
    EXPECT_EQ(solutions[i].metadataValue("num_controls").value_or(""), "2");
  }
  std::printf(
      "effort split: one actuator %.10f, two %.10f (ratio %.8f), weights 1 and 3 %.10f "
      "(ratio %.8f)\n",
      objective[0], objective[1], objective[1] / objective[0], objective[2],
      objective[2] / objective[0]);
  EXPECT_NEAR(objective[1] / objective[0], 0.5, 1e-6);
  EXPECT_NEAR(objective[2] / objective[0], 0.75, 1e-6);
}

TEST(SolveCommand, AFailedSolveWritesItsLastIterateAndExitsOne) {
  TempDir dir;
  std::string text = swingUpProblem();
  text += "max-iterations = 2\n";  // appended to [solver], the last table
  const std::string sol = dir.file("sol.sto");
  const MuscoRun run =
      runMusco("solve " + dir.write("p.toml", text) + " --output " + sol + " --quiet");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.err.find("Maximum_Iterations_Exceeded"), std::string::npos) << run.err;
  const Table t = readTable(sol);
  EXPECT_EQ(t.metadataValue("success").value_or(""), "false");
  EXPECT_EQ(t.metadataValue("status").value_or(""), "Maximum_Iterations_Exceeded");
}

// [solver] ipopt-option sets Ipopt options after musco's own (here max_iter over
// max-iterations), and `--ipopt-option` after the file's: the last one set wins.
TEST(SolveCommand, IpoptOptionsOfTheFileAndTheCommandLineOverrideMuscosSettings) {
  TempDir dir;
  const std::string sol = dir.file("sol.sto");
  const std::string problem =
      dir.write("p.toml", swingUpProblem() + "ipopt-option = [\"max_iter=2\"]\n");
  MuscoRun run = runMusco("solve " + problem + " --output " + sol + " --quiet");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("Maximum_Iterations_Exceeded (FAILED), 2 iterations"), std::string::npos)
      << run.out;
  run = runMusco("solve " + problem + " --output " + sol + " --quiet --ipopt-option max_iter=4");
  EXPECT_EQ(run.exitCode, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("Maximum_Iterations_Exceeded (FAILED), 4 iterations"), std::string::npos)
      << run.out;
  // Without them the same problem converges (18 iterations, SolveCommand.TheBundledExampleSolves
  // pins its objective).
  run = runMusco("solve " + dir.write("q.toml", swingUpProblem()) + " --output " + sol +
                 " --quiet");
  EXPECT_EQ(run.exitCode, 0) << run.out << run.err;
  // A bad command-line entry: exit 2, nothing written.
  std::filesystem::remove(sol);
  for (const char* bad : {"max_iter", "bogus_option=1", "max_iter=two"}) {
    run = runMusco("solve " + problem + " --output " + sol + " --quiet --ipopt-option " + bad);
    EXPECT_EQ(run.exitCode, 2) << bad << run.out << run.err;
    EXPECT_NE(run.err.find("--ipopt-option"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(sol)) << bad;
  }
}

/// The pendulum with a second point mass on an elbow pin below the bob; `locked`: the elbow's
/// <locked> flag.
std::string doublePendulum(bool locked) {
  std::string osim = test::slurp(test::pendulumModel());
  const std::string bob = "\t\t\t\t</Body>\n";
  osim.insert(osim.find(bob) + bob.size(),
              "<Body name=\"link2\"><mass>0.5</mass><mass_center>0 -0.3 0</mass_center>"
              "<inertia>0 0 0 0 0 0</inertia></Body>\n");
  const std::string joints = "\t\t\t\t</PinJoint>\n";
  osim.insert(
      osim.find(joints) + joints.size(),
      std::string("<PinJoint name=\"elbow\"><socket_parent_frame>bob_elbow</socket_parent_frame>"
                  "<socket_child_frame>link2_offset</socket_child_frame><coordinates>"
                  "<Coordinate name=\"phi\"><default_value>0</default_value><range>-3 3"
                  "</range><locked>") +
          (locked ? "true" : "false") +
          "</locked></Coordinate></coordinates><frames><PhysicalOffsetFrame "
          "name=\"bob_elbow\"><socket_parent>/bodyset/bob</socket_parent><translation>0 "
          "-0.5 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>"
          "<PhysicalOffsetFrame name=\"link2_offset\"><socket_parent>/bodyset/link2"
          "</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation>"
          "</PhysicalOffsetFrame></frames></PinJoint>\n");
  return osim;
}

// A locked elbow and a welded elbow give the same one-coordinate problem (the locked one at its
// default 0, the weld at the default pose): the same optimum; a bound on the locked coordinate
// is refused as no state.
TEST(SolveCommand, ALockedCoordinateAndAWeldedJointGiveTheSameProblem) {
  TempDir dir;
  const std::string locked = dir.write("locked.osim", doublePendulum(true));
  const std::string free = dir.write("free.osim", doublePendulum(false));
  auto onModel = [&](const std::string& model, const std::string& modelKeys) {
    std::string text = swingUpProblem();
    text.replace(text.find(test::pendulumModel()), test::pendulumModel().size(), model);
    text.replace(text.find("\n\n[transcription]"), 2, "\n" + modelKeys + "\n\n");
    return text;
  };
  const std::vector<Table> solutions =
      solveAll(dir, {onModel(locked, ""), onModel(free, "weld = [\"elbow\"]")});
  ASSERT_EQ(solutions.size(), 2u);
  EXPECT_EQ(solutions[0].labels, solutions[1].labels);
  const double a = headerNumber(solutions[0], "objective"),
               b = headerNumber(solutions[1], "objective");
  std::printf("locked elbow %.12f, welded elbow %.12f (single pendulum %.6f)\n", a, b, 0.066475);
  EXPECT_NEAR(a, b, 1e-10 * a);
  EXPECT_GT(a, 0.07);  // the heavier pendulum needs more effort

  std::string bad = onModel(locked, "");
  bad.insert(bad.find("\"/forceset/tau\""), "\"/jointset/elbow/phi/value\" = [0, 1]\n");
  const MuscoRun run = runMusco("solve " + dir.write("bad.toml", bad) + " --output " +
                                dir.file("bad.sto") + " --quiet");
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("is a locked or coupled coordinate's, not a state"), std::string::npos)
      << run.err;
}

TEST(SolveCommand, TheBundledExampleSolves) {
  TempDir dir;
  const MuscoRun run =
      runMusco("solve " + test::sourcePath("examples/pendulum_swing_up_solve.toml") + " --output " +
               dir.file("sol.sto") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  std::cout << run.out;
  EXPECT_NE(run.out.find("Solve_Succeeded"), std::string::npos);
  EXPECT_NE(run.out.find("output: " + dir.file("sol.sto")), std::string::npos);
}

// Two coordinates: the states are interleaved (value, speed per coordinate, Moco's order), so the
// explicit dynamics must put q̇_i and u̇_i in those rows. The example is the double pendulum of
// tests/dynamics (MultibodyDynamics.DoublePendulumReaches…), whose Hermite–Simpson objective at 20
// intervals is 1.92178061 there; before the rows followed the states this example gave 2.3477.
TEST(SolveCommand, DoublePendulumExampleEqualsTheLibraryProblem) {
  TempDir dir;
  const MuscoRun run =
      runMusco("solve " + test::sourcePath("examples/double_pendulum_reach_solve.toml") +
               " --output " + dir.file("sol.sto") + " --quiet");
  ASSERT_EQ(run.exitCode, 0) << run.out << run.err;
  const Table sol = readTable(dir.file("sol.sto"));
  const double objective = headerNumber(sol, "objective");
  std::printf("double pendulum example: objective %.10f (library problem 1.92178061)\n", objective);
  EXPECT_NEAR(objective, 1.92178061, 2e-8);
  EXPECT_NEAR(sol.column("/jointset/shoulder/q0/value")[sol.numRows() - 1], M_PI / 2, 1e-12);
  EXPECT_NEAR(sol.column("/jointset/elbow/q1/value")[sol.numRows() - 1], -M_PI / 4, 1e-12);
}

}  // namespace
}  // namespace musco

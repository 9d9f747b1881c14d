// The generic suite (architecture.md habit 6): every function of every test problem, and the
// reusable building blocks, checked for finite values, derivatives against central finite
// differences, and declared-vs-actual sparsity, at random points.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "../model/simbody_test_models.hpp"
#include "dynamics/body_mass_parameters.hpp"
#include "dynamics/kinematic_constraint_function.hpp"
#include "dynamics/multibody_explicit_dynamics.hpp"
#include "dynamics/multibody_implicit_residual.hpp"
#include "dynamics/musculoskeletal_problem.hpp"
#include "io/osim_reader.hpp"
#include "model/geometry_batch.hpp"
#include "model/simbody_model.hpp"
#include "muscle/muscle_conversion.hpp"
#include "ocp/constraints/state_deviation_constraint.hpp"
#include "ocp/function_check.hpp"
#include "ocp/goals/average_speed_goal.hpp"
#include "ocp/goals/periodicity_goal.hpp"
#include "ocp/goals/scaled_tracking_residual.hpp"
#include "ocp/goals/squared_variables_goals.hpp"
#include "ocp/goals/state_tracking_goal.hpp"
#include "ocp/squared_residual.hpp"
#include "ocp/time_scaled_function.hpp"
#include "test_problems.hpp"

namespace musco::testing {
namespace {

std::vector<std::shared_ptr<const OcpFunction>> registry() {
  std::vector<std::shared_ptr<const OcpFunction>> all;
  all.push_back(std::make_shared<PendulumDynamics>());
  all.push_back(std::make_shared<ImplicitResidual>());
  all.push_back(std::make_shared<NonlinearCost>());
  all.push_back(std::make_shared<NonlinearEndpoint>());
  all.push_back(std::make_shared<LinearFunction>(
      "linear", 4, 3, std::vector<LinearTerm>{{0, 1, 2.0}, {2, 3, -1.5}, {1, 0, 0.25}},
      std::vector<double>{1, 2, 3}));
  all.push_back(std::make_shared<SumOfSquares>(
      "sum of squares", 4, std::vector<SquaredTerm>{{0, 1.0, 0.5}, {3, 0.01, -2.0}}));
  all.push_back(std::make_shared<BrachistochroneDynamics>());
  all.push_back(std::make_shared<FinalTimeGoal>(3));
  // A free final time's scaling, around a nonlinear function (t_f in column 4).
  all.push_back(std::make_shared<TimeScaledFunction>(std::make_shared<BrachistochroneDynamics>(), 4,
                                                     0.2, 1.1));
  all.push_back(
      std::make_shared<TimeScaledFunction>(std::make_shared<FinalTimeGoal>(5), 4, 0.0, 2.0));
  // State tracking: a reference row per grid point (the checks use grid 0..4).
  Eigen::MatrixXd reference(5, 2);
  reference << 0.1, -0.3, 0.2, 0.4, -0.5, 0.0, 1.0, -1.0, 0.7, 0.25;
  all.push_back(std::make_shared<StateTrackingGoal>("state tracking", 4, std::vector<int>{3, 1},
                                                    std::vector<double>{2.0, 0.5}, reference));
  all.push_back(std::make_shared<StateDeviationConstraint>(
      "state deviation", 4, std::vector<int>{3, 1}, reference, std::vector<std::string>{"a", "b"}));
  // EMG-style tracking with scale-factor columns (4 shared by rows 0 and 2, 3 by row 1), and
  // its cost form, whose Hessian holds the (z_c, z_p) products.
  Eigen::MatrixXd scaled(5, 3);
  scaled << 0.1, 0.3, 0.2, 0.4, 0.5, 0.0, 1.0, 0.8, 0.7, 0.25, 0.6, 0.9, 0.05, 0.35, 0.45;
  const auto scaledTracking = std::make_shared<ScaledTrackingResidual>(
      "scaled tracking", 5, std::vector<int>{0, 1, 2}, std::vector<int>{4, 3, 4}, scaled);
  all.push_back(scaledTracking);
  all.push_back(
      std::make_shared<SquaredResidual>(scaledTracking, std::vector<double>{1.0, 2.0, 0.5}));
  // Endpoint goals over [z_0 | z_N] with n_z = 5 (column 4 the final time when free).
  const auto periodicity = makePeriodicityResidual(
      "periodicity", 5, {{0, 0, false}, {1, 2, true}, {2, 1, false}, {3, 3, true}});
  all.push_back(periodicity);
  all.push_back(std::make_shared<SquaredResidual>(periodicity, std::vector<double>{1, 2, 0.5, 3}));
  const auto freeSpeed = std::make_shared<AverageSpeedGoal>("average speed", 5, 1, 1.3, -2.0, 4);
  all.push_back(freeSpeed);
  all.push_back(std::make_shared<SquaredResidual>(freeSpeed, std::vector<double>{2.5}));
  const auto fixedSpeed =
      std::make_shared<AverageSpeedGoal>("average speed, fixed t_f", 5, 2, -0.4, 0.1, -1, 1.7);
  all.push_back(fixedSpeed);
  all.push_back(std::make_shared<SquaredResidual>(fixedSpeed, std::vector<double>{0.7}));
  // A nonlinear residual with a Hessian of its own (two rows, shared columns).
  all.push_back(std::make_shared<SquaredResidual>(std::make_shared<PendulumDynamics>(),
                                                  std::vector<double>{0.5, 2.0, 1.0}));
  all.push_back(makeSumSquaredStatesGoal("sum of squared states", 5, {0, 2}, {1.5, 0.25}));
  all.push_back(makeSquaredVariablesRegularization("implicit accelerations", 5, {4, 3}));
  return all;
}

void expectGood(const OcpFunction& f, std::mt19937& rng) {
  std::uniform_real_distribution<double> dist(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> z(f.numInputs()), w(f.numOutputs());
    for (double& v : z) v = dist(rng);
    for (double& v : w) v = dist(rng);
    const PointContext ctx{trial, 0.1 * trial, trial % 2 == 1};
    const FunctionCheck c = checkFunction(f, ctx, z, w);
    EXPECT_TRUE(c.finite) << f.getName();
    EXPECT_LT(c.jacobianError, 1e-6) << c.describe();
    EXPECT_LT(c.hessianError, 1e-6) << c.describe();
    EXPECT_EQ(c.undeclaredJacobian, 0) << c.describe();
    EXPECT_EQ(c.undeclaredHessian, 0) << c.describe();
  }
}

TEST(FunctionRegistry, EveryFunctionHasExactDerivativesAndDeclaresItsSparsity) {
  std::mt19937 rng(42);
  for (const auto& f : registry()) expectGood(*f, rng);
  for (const OcpProblem& p :
       {doubleIntegrator(), linkedDoubleIntegrator(), implicitFirstOrder(true), nonlinearProblem(),
        brachistochrone(), slidingMassMinimumTime()})
    for (const OcpFunction* f : p.functions()) expectGood(*f, rng);
}

// ---- The Simbody functions (dynamics/): derivatives by central differences through Simbody,
// checked against independent central differences of their calc (Jacobian, step 1e-5) and of
// their calcJacobian (Hessian, the exact-Hessian option; step 1e-3, large enough that the
// Jacobian's own differencing noise, ~1e-10, does not dominate), at operating points of the
// bundled pendulums and the two-link arm with its tip on a line: angles within ±1.5 rad, speeds
// within ±3 rad/s, controls within ±1, accelerations within ±8 rad/s², λ within ±10 N, masses
// within [0.5, 3] kg.

constexpr double kMuscleHessianStep = 1e-5;

struct SimbodyCase {
  std::shared_ptr<const OcpFunction> function;
  std::vector<std::pair<double, double>> ranges;  // per input
  /// The Hessian reference's step: 1e-3, or kMuscleHessianStep for the muscle functions, whose
  /// curvature length in q is ~2 cm (the tendon's exponential curve): at 1e-3 the reference's own
  /// truncation error reaches 1e-2 there.
  double hessianStep = 1e-3;
};

std::vector<double> operatingPoint(const SimbodyCase& c, std::mt19937& rng) {
  std::vector<double> z;
  for (const auto& [lo, hi] : c.ranges) z.push_back(std::uniform_real_distribution<>(lo, hi)(rng));
  return z;
}

constexpr std::pair<double, double> kAngle{-1.5, 1.5}, kSpeed{-3, 3}, kControl{-1, 1},
    kAcceleration{-8, 8}, kMultiplier{-10, 10}, kCorrection{-0.1, 0.1}, kMass{0.5, 3};

PointOnLine tipOnLine(const test::TwoLink& arm) {
  PointOnLine tip;
  tip.body = 2;
  tip.station = {0, -arm.l2, 0};
  tip.point = {0, -0.6, 0};
  tip.normals = Eigen::Vector3d(0, 1, 0);
  return tip;
}

TEST(FunctionRegistry, SimbodyFunctionsAgreeWithIndependentCentralDifferences) {
  const SimbodyModel single(
      readOsim(std::string(MUSCO_SOURCE_DIR) + "/models/pendulum/single_pendulum.osim"));
  const SimbodyModel twin(
      readOsim(std::string(MUSCO_SOURCE_DIR) + "/models/pendulum/double_pendulum.osim"));
  const test::TwoLink arm;
  ModelSpec armSpec = arm.spec(false);
  armSpec.bodies[2].inertia = {0.02, 0.03, 0.04, 0.001, -0.002, 0.003};  // beyond point masses
  const SimbodyModel twoLink(armSpec);
  std::vector<SimbodyCase> cases;
  // Pendulum, z = [θ, ω | τ | υ | m]: explicit dynamics; implicit residual with the bob's mass.
  cases.push_back({std::make_shared<MultibodyExplicitDynamics>(
                       single, std::vector<int>{0}, Eigen::VectorXd::Zero(1), 3,
                       MultibodyColumns{{0}, {1}}, std::vector<CoordinateActuation>{{0, 10, 2}}),
                   {kAngle, kSpeed, kControl}});
  {
    MultibodyEvaluator e(single, {0}, Eigen::VectorXd::Zero(1), 5, {{0}, {1}}, {{0, 10, 2}},
                         nullptr);
    e.setBodyMasses(std::make_shared<BodyMassParameters>(single, std::vector<int>{0},
                                                         Eigen::VectorXd::Zero(1), nullptr,
                                                         std::vector<BodyMassParameter>{{1, 4}}));
    cases.push_back(
        {std::make_shared<MultibodyImplicitResidual>(std::move(e), 5, std::vector<int>{3}),
         {kAngle, kSpeed, kControl, kAcceleration, kMass}});
  }
  // Explicit dynamics with the bob's mass, z = [θ, ω | τ | m].
  cases.push_back({std::make_shared<MultibodyExplicitDynamics>(
                       single, std::vector<int>{0}, Eigen::VectorXd::Zero(1), 4,
                       MultibodyColumns{{0}, {1}}, std::vector<CoordinateActuation>{{0, 10, 2}},
                       nullptr, std::vector<BodyMassParameter>{{1, 3}}),
                   {kAngle, kSpeed, kControl, kMass}});
  // Double pendulum as `musco solve` lays it out, z = [q0, u0, q1, u1 | x0, x1 | υ0, υ1].
  const MultibodyColumns interleaved{{0, 2}, {1, 3}, {0, 2}, {1, 3}};
  const std::vector<CoordinateActuation> twinActuators{{0, 10, 4}, {1, 10, 5}};
  cases.push_back(
      {std::make_shared<MultibodyExplicitDynamics>(
           twin, std::vector<int>{0, 1}, Eigen::VectorXd::Zero(2), 8, interleaved, twinActuators),
       {kAngle, kSpeed, kAngle, kSpeed, kControl, kControl, kAcceleration, kAcceleration}});
  cases.push_back({std::make_shared<MultibodyImplicitResidual>(
                       twin, std::vector<int>{0, 1}, Eigen::VectorXd::Zero(2), 8, interleaved,
                       std::vector<int>{6, 7}, twinActuators),
                   cases.back().ranges});
  // Two-link arm (link 2 with inertia) with its tip on a line,
  // z = [q0 q1 u0 u1 | x0 x1 | υ0 υ1 λ γ | m1 m2].
  const std::vector<std::pair<double, double>> armRanges{
      kAngle,        kAngle,        kSpeed,      kSpeed,      kControl, kControl,
      kAcceleration, kAcceleration, kMultiplier, kCorrection, kMass,    kMass};
  auto evaluator = [&] {
    return MultibodyEvaluator(twoLink, {0, 1}, Eigen::VectorXd::Zero(2), 12, {{0, 1}, {2, 3}},
                              {{0, 10, 4}, {1, 10, 5}}, nullptr, {tipOnLine(arm)});
  };
  {
    MultibodyEvaluator e = evaluator();
    e.setBodyMasses(std::make_shared<BodyMassParameters>(
        twoLink, std::vector<int>{0, 1}, Eigen::VectorXd::Zero(2), nullptr,
        std::vector<BodyMassParameter>{{1, 10}, {2, 11}}));
    cases.push_back({std::make_shared<MultibodyImplicitResidual>(
                         std::move(e), 12, std::vector<int>{6, 7}, std::vector<int>{8}),
                     armRanges});
  }
  cases.push_back({std::make_shared<MultibodyExplicitDynamics>(
                       twoLink, std::vector<int>{0, 1}, Eigen::VectorXd::Zero(2), 12,
                       MultibodyColumns{{0, 1}, {2, 3}},
                       std::vector<CoordinateActuation>{{0, 10, 4}, {1, 10, 5}}, nullptr,
                       std::vector<BodyMassParameter>{{1, 10}, {2, 11}}),
                   armRanges});
  for (ConstraintLevel level :
       {ConstraintLevel::Position, ConstraintLevel::Velocity, ConstraintLevel::Acceleration})
    cases.push_back(
        {std::make_shared<KinematicConstraintFunction>(
             evaluator(), 12, level,
             level == ConstraintLevel::Acceleration ? std::vector<int>{6, 7} : std::vector<int>{}),
         armRanges});
  cases.push_back(
      {std::make_shared<VelocityCorrectionFunction>(evaluator(), 12, std::vector<int>{9}),
       armRanges});

  // The hanging mass lifted by its DeGrooteFregly2016 muscle (models/hanging_mass), as
  // dynamics/musculoskeletal_problem lays it out, rigid and compliant tendon, both modes: the
  // stacked multibody + muscle dynamics, the implicit residual with the muscle's force column,
  // the tendon equilibrium at (q, u). Ranges: height 0.13–0.17 m (the muscle near l_opt),
  // speed ±0.3 m/s, activations and excitations 0.05–1, F̃T 0.05–0.5, ζ ±5 /s, υ ±8 m/s².
  const ModelSpec hanging =
      readOsim(std::string(MUSCO_SOURCE_DIR) + "/models/hanging_mass/hanging_mass.osim");
  const SimbodyModel hangingModel(hanging);
  const MuscleGeometry hangingGeometry(hanging);
  std::vector<std::unique_ptr<MusculoskeletalProblem>> problems;
  std::vector<std::unique_ptr<OcpProblem>> ocps;
  for (bool implicit : {false, true})
    for (bool rigid : {false, true}) {
      DeGrooteFregly2016Overrides overrides;
      overrides.ignoreTendonCompliance = rigid;
      overrides.tendonDynamicsMode = TendonDynamicsMode::Implicit;
      MusculoskeletalModel m;
      m.spec = &hanging;
      m.model = &hangingModel;
      m.coordinates = {0};
      m.muscles = {
          DeGrooteFregly2016Muscle(convertToDeGrooteFregly2016(hanging.muscles[0], overrides))};
      m.muscleIndices = {0};
      m.geometry = &hangingGeometry;
      problems.push_back(std::make_unique<MusculoskeletalProblem>(std::move(m), implicit));
      ocps.push_back(std::make_unique<OcpProblem>(0.0, 1.0));
      problems.back()->addVariables(*ocps.back(), problems.back()->defaultVariables());
      problems.back()->addDynamics(*ocps.back());
      std::vector<std::pair<double, double>> ranges;
      for (VariableKind kind :
           {VariableKind::State, VariableKind::Control, VariableKind::Algebraic})
        for (const VariableInfo& v : ocps.back()->getVariables(kind)) {
          const std::string& n = v.name;
          auto ends = [&](const std::string& s) {
            return n.size() >= s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0;
          };
          ranges.push_back(ends("/value")   ? std::make_pair(0.13, 0.17)
                           : ends("/speed") ? std::make_pair(-0.3, 0.3)
                           : ends("/accel") ? kAcceleration
                           : ends("normalized_tendon_force") &&
                                   n.find("implicitderiv") != std::string::npos
                               ? std::make_pair(-5.0, 5.0)
                           : ends("normalized_tendon_force") ? std::make_pair(0.05, 0.5)
                                                             : std::make_pair(0.05, 1.0));
        }
      const OcpProblem& ocp = *ocps.back();
      cases.push_back({std::shared_ptr<const OcpFunction>(ocp.getDynamics(), [](auto*) {}), ranges,
                       kMuscleHessianStep});
      for (const PathConstraint& pc : ocp.getPathConstraints())
        cases.push_back({pc.function, ranges, kMuscleHessianStep});
    }

  std::mt19937 rng(11);
  for (const SimbodyCase& c : cases) {
    const OcpFunction& f = *c.function;
    double jacobian = 0, hessian = 0;
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<double> z = operatingPoint(c, rng);
      std::vector<double> w(f.numOutputs());
      for (double& v : w) v = std::uniform_real_distribution<>(-1.5, 1.5)(rng);
      const FunctionCheck j = checkFunction(f, {0, 0.0, false}, z, w, 1e-5, 1e-6);
      const FunctionCheck h = checkFunction(f, {0, 0.0, false}, z, w, c.hessianStep, 1e-6);
      EXPECT_TRUE(j.finite && h.finite) << f.getName();
      EXPECT_EQ(j.undeclaredJacobian, 0) << j.describe();
      EXPECT_EQ(j.undeclaredHessian, 0) << j.describe();
      jacobian = std::max(jacobian, j.jacobianError);
      hessian = std::max(hessian, h.hessianError);
      if (h.hessianError > 1e-3) std::printf("  %s\n", h.describe().c_str());
    }
    std::printf(
        "%-28s %2d inputs: Jacobian %.2e, Hessian %.2e (relative, vs central "
        "differences)\n",
        f.getName().c_str(), f.numInputs(), jacobian, hessian);
    EXPECT_LT(jacobian, 1e-6) << f.getName();
    EXPECT_LT(hessian, 1e-3) << f.getName();
  }
}

// The checker itself must fail on wrong derivatives and on undeclared entries.
class WrongFunction : public OcpFunction {
 public:
  explicit WrongFunction(bool declareAll) : OcpFunction("wrong", 2, 1) {
    if (declareAll)
      setSparsity({{0, 0}, {0, 1}}, {{0, 0}, {1, 1}});
    else
      setSparsity({{0, 0}}, {{0, 0}});
  }
  // y = z0² + z0 z1... declared derivative forgets the z1 terms; z1² Hessian scaled wrong.
  void calc(const PointContext&, const double* z, double* y) const override {
    y[0] = z[0] * z[0] + z[1] * z[1];
  }
  void calcJacobian(const PointContext&, const double* z, double* j) const override {
    j[0] = 2 * z[0];
    if (getJacobianPattern().size() > 1) j[1] = 3 * z[1];  // wrong: should be 2 z1
  }
  void calcHessian(const PointContext&, const double*, const double* w, double* h) const override {
    h[0] = 2 * w[0];
    if (getHessianPattern().size() > 1) h[1] = 3 * w[0];  // consistent with the wrong Jacobian
  }
};

TEST(FunctionCheck, DetectsWrongDerivativesAndUndeclaredSparsity) {
  const FunctionCheck wrong = checkFunction(WrongFunction(true), {}, {0.3, 0.7}, {1.0});
  EXPECT_GT(wrong.jacobianError, 0.1);
  EXPECT_NE(wrong.jacobianWorst.find("Jacobian (0, 1)"), std::string::npos) << wrong.describe();
  const FunctionCheck undeclared = checkFunction(WrongFunction(false), {}, {0.3, 0.7}, {1.0});
  EXPECT_EQ(undeclared.undeclaredJacobian, 1);
  EXPECT_LT(undeclared.jacobianError, 1e-8);
  EXPECT_NE(undeclared.undeclared.find("Jacobian (0, 1)"), std::string::npos);
}

TEST(FunctionCheck, DetectsWrongHessian) {
  class BadHessian : public OcpFunction {
   public:
    BadHessian() : OcpFunction("bad hessian", 1, 1) { setSparsity({{0, 0}}, {{0, 0}}); }
    void calc(const PointContext&, const double* z, double* y) const override {
      y[0] = z[0] * z[0] * z[0];
    }
    void calcJacobian(const PointContext&, const double* z, double* j) const override {
      j[0] = 3 * z[0] * z[0];
    }
    void calcHessian(const PointContext&, const double* z, const double* w,
                     double* h) const override {
      h[0] = 3 * z[0] * w[0];  // should be 6 z w
    }
  };
  const FunctionCheck c = checkFunction(BadHessian(), {}, {0.8}, {2.0});
  EXPECT_GT(c.hessianError, 0.4);
  EXPECT_LT(c.jacobianError, 1e-6);
}

}  // namespace
}  // namespace musco::testing

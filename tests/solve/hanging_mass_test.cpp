// A hanging mass lifted by one DeGrooteFregly2016 muscle in minimum time
// (examples/hanging_mass_solve.toml, Moco's exampleHangingMuscle): muscles in the full-dynamics
// path, with lMT, vMT and the moment arm functions of (q, u) (issue 12 acceptance).
//  - Explicit and implicit multibody dynamics give the same optimum.
//  - The solution's excitation, integrated by RK4 through a model written here by hand
//    (lMT = q, vMT = u, m u̇ = m g − F_T) with the muscle's *explicit* tendon dynamics, reaches
//    the target at rest: an independent check of the implicit tendon constraint, the muscle's
//    moment arm and force sign in the Simbody dynamics, and the transcription.
//  - The new functions' derivatives against central differences at the solution's mesh points
//    and midpoints (muscle columns exact, q/u columns differenced through Simbody).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ocp/function_check.hpp"
#include "solve/problem_file.hpp"
#include "solve/solve_case.hpp"
#include "solve_test_util.hpp"

namespace musco {
namespace {

using test::TempDir;

constexpr double kMass = 0.5, kGravity = 9.81;

struct Solved {
  std::unique_ptr<SolveCase> prepared;
  SolveSolution solution;
  int column(const std::string& name) const {
    const OcpProblem& ocp = *prepared->ocp;
    int offset = 0;
    for (VariableKind kind :
         {VariableKind::State, VariableKind::Control, VariableKind::Algebraic}) {
      const auto& vars = ocp.getVariables(kind);
      for (size_t i = 0; i < vars.size(); ++i)
        if (vars[i].name == name) return offset + static_cast<int>(i);
      offset += static_cast<int>(vars.size());
    }
    ADD_FAILURE() << "no variable " << name;
    return 0;
  }
};

Solved solve(const std::string& mode, const std::string& tendon,
             const std::string& scheme = "hermite-simpson") {
  TempDir dir;
  Solved s;
  s.prepared = prepareSolve(
      readProblemFile(dir.write("p.toml", test::hangingMassProblem(mode, tendon, scheme))));
  s.solution = solveCase(*s.prepared, false);
  EXPECT_TRUE(s.solution.result.success) << s.solution.result.statusText;
  return s;
}

TEST(HangingMass, ExplicitAndImplicitMultibodyDynamicsAgree) {
  const Solved e = solve("explicit", "compliant"), i = solve("implicit", "compliant");
  const double tf = e.solution.times.back();
  const double dt = std::abs(tf - i.solution.times.back()) / tf;
  double rms = 0;
  const char* names[] = {"/jointset/joint/height/value", "/jointset/joint/height/speed",
                         "/forceset/muscle/activation", "/forceset/muscle/normalized_tendon_force"};
  for (const char* name : names)
    rms += (e.solution.trajectory.col(e.column(name)) - i.solution.trajectory.col(i.column(name)))
               .squaredNorm();
  rms = std::sqrt(rms / (4.0 * static_cast<double>(e.solution.trajectory.rows())));
  std::printf(
      "hanging mass: minimum time %.10f s (explicit) vs %.10f s (implicit), relative %.2e; "
      "state RMS %.2e\n",
      tf, i.solution.times.back(), dt, rms);
  EXPECT_GT(tf, 0.05);  // strictly inside the time bounds: the lift itself limits it
  EXPECT_LT(tf, 1.0);
  EXPECT_NEAR(tf, 0.06586, 5e-6);  // README: t_f = 0.06586 s
  EXPECT_LT(dt, 5.1e-11);          // README: both modes agree to 1.7e-11 (×3)
  EXPECT_LT(rms, 1e-3);
}

/// RK4 through the hand-written model, the excitation interpolated linearly over the grid
/// (mesh points and midpoints). Returns the final (q, u).
std::pair<double, double> integrate(const Solved& s, bool compliant, int steps) {
  const DeGrooteFregly2016Muscle& muscle = s.prepared->model->muscles.at(0);
  const std::vector<double>& t = s.solution.times;
  const Eigen::MatrixXd& Z = s.solution.trajectory;
  const int cq = s.column("/jointset/joint/height/value"),
            cu = s.column("/jointset/joint/height/speed");
  const int ca = s.column("/forceset/muscle/activation"), ce = s.column("/forceset/muscle");
  const int cx = compliant ? s.column("/forceset/muscle/normalized_tendon_force") : -1;
  auto excitation = [&](double time) {
    size_t k = 0;
    while (k + 2 < t.size() && t[k + 1] < time) ++k;
    const double w = std::clamp((time - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0);
    return (1 - w) * Z(static_cast<Eigen::Index>(k), ce) +
           w * Z(static_cast<Eigen::Index>(k + 1), ce);
  };
  using State = Eigen::Vector4d;  // q, u, a, x
  auto f = [&](double time, const State& y) {
    const double q = y[0], u = y[1], a = y[2], x = y[3];
    const double force = compliant ? muscle.calcTendonForce(x) : [&] {
      const RigidTendonForce r = muscle.calcRigidTendonForceCoefficients(q, u);
      return r.slope * a + r.offset;
    }();
    State d;
    d[0] = u;
    d[1] = kGravity - force / kMass;  // gravity along +x (down), the muscle pulls up
    d[2] = muscle.getActivationDynamics().calcDerivative(excitation(time), a);
    d[3] = compliant ? muscle.calcExplicitTendonDynamics(q, u, a, x).normTendonForceDerivative : 0;
    return d;
  };
  State y(Z(0, cq), Z(0, cu), Z(0, ca), compliant ? Z(0, cx) : 0.0);
  const double h = t.back() / steps;
  for (int n = 0; n < steps; ++n) {
    const double tn = n * h;
    const State k1 = f(tn, y), k2 = f(tn + h / 2, y + h / 2 * k1),
                k3 = f(tn + h / 2, y + h / 2 * k2), k4 = f(tn + h, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return {y[0], y[1]};
}

TEST(HangingMass, ForwardIntegrationOfTheExcitationReachesTheTargetAtRest) {
  for (const char* tendon : {"compliant", "rigid"}) {
    const bool compliant = std::string(tendon) == "compliant";
    const Solved s = solve("explicit", tendon);
    const auto [q, u] = integrate(s, compliant, 20000);
    const double tf = s.solution.times.back();
    std::printf(
        "hanging mass, %s tendon: t_f %.6f s; RK4 from the solution's excitation ends at "
        "height %.3e m from the target, speed %.3e m/s (lift 1e-2 m)\n",
        tendon, tf, q - 0.14, u);
    // The excitation is interpolated linearly between grid points (the transcription's own
    // control interpolant differs at O(h²)); what remains is that and the collocation error.
    // Pinned at the measured figures (README, docs/solve.md) with a factor-2 margin: compliant
    // 1.4e-7 m and 1.9e-4 m/s, rigid 1.7e-8 m and 1.7e-7 m/s.
    EXPECT_LT(std::abs(q - 0.14), compliant ? 3e-7 : 4e-8) << tendon;
    EXPECT_LT(std::abs(u), compliant ? 4e-4 : 4e-7) << tendon;
  }
}

TEST(HangingMass, MuscleDrivenFunctionsMatchCentralDifferencesAtTheSolution) {
  for (const char* mode : {"explicit", "implicit"})
    for (const char* tendon : {"compliant", "rigid"}) {
      const Solved s = solve(mode, tendon);
      const OcpProblem& ocp = *s.prepared->ocp;
      std::vector<const OcpFunction*> functions{ocp.getDynamics()};
      for (const auto& p : ocp.getPathConstraints()) functions.push_back(p.function.get());
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> weight(-1, 1);
      double worstJacobian = 0, worstHessian = 0;
      for (Eigen::Index k : {Eigen::Index(0), Eigen::Index(13), Eigen::Index(40), Eigen::Index(79)})
        for (const auto& f : functions) {
          std::vector<double> z(s.solution.trajectory.cols());
          for (size_t j = 0; j < z.size(); ++j) z[j] = s.solution.trajectory(k, j);
          std::vector<double> w(f->numOutputs());
          for (double& wi : w) wi = weight(rng);
          const PointContext ctx{static_cast<int>(k), s.solution.times[k], k % 2 == 1};
          const FunctionCheck c = checkFunction(*f, ctx, z, w);
          EXPECT_TRUE(c.finite) << f->getName();
          EXPECT_LT(c.jacobianError, 1e-6)
              << mode << " " << tendon << " " << f->getName() << ": " << c.describe();
          // The Hessian's q, u pairs are second differences (step 1e-4·max(1, |z|) for the
          // multibody functions, 1e-5 for the tendon equilibrium, whose q-curvature length is
          // ~2 cm: ∂c/∂q ≈ −124 N/m, ∂²c/∂q² ≈ −5300 N/m²); their truncation error is what
          // shows here, measured 5.2e-5 relative at most (the rigid tendon's dynamics).
          EXPECT_LT(c.hessianError, 2e-4)
              << mode << " " << tendon << " " << f->getName() << ": " << c.describe();
          EXPECT_EQ(c.undeclaredJacobian, 0) << f->getName() << ": " << c.describe();
          EXPECT_EQ(c.undeclaredHessian, 0) << f->getName() << ": " << c.describe();
          worstJacobian = std::max(worstJacobian, c.jacobianError);
          worstHessian = std::max(worstHessian, c.hessianError);
        }
      std::printf(
          "hanging mass %s/%s: worst Jacobian error %.2e, Hessian %.2e over %zu functions "
          "at 4 grid points\n",
          mode, tendon, worstJacobian, worstHessian, functions.size());
    }
}

}  // namespace
}  // namespace musco

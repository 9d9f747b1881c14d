// The forward simulation's CVODES Jacobian (verify/forward_ode.hpp: forward differences in q
// and u with the moment arms of the unperturbed point reused for u, exact columns for the
// muscle states) against central differences of the right-hand side, on the rajagopal18
// preset's solution (examples/rajagopal18_inverse.toml): 18 muscles, 10 compliant tendons,
// point of the solve at every fifth grid point (mesh points and midpoints), open loop and with
// PD tracking gains.
#include "verify/forward_ode.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "../inverse/example_options.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "verify/inverse_forward_problem.hpp"

namespace musco::testing {
namespace {

struct JacobianError {
  // |J − J_cd| / (1 + max_j |J_cd,ij|) (row i's scale), over the q, u columns (forward
  // differences) and over the muscle-state columns (exact)
  double worst = 0, worstMuscle = 0;
  int row = -1, col = -1, points = 0, muscleColumns = 0, states = 0;
  double analytic = 0, differences = 0;
};

// Central differences with h_j = 1e-6·max(1, |y_j|) at the grid states of the reference.
void compare(const ForwardProblem& p, const ForwardOptions& options, JacobianError& out) {
  const GridInterpolation grid(p.times, p.scheme);
  const internal::ForwardOde ode(p, grid, options);
  const int n = ode.numStates(), E = p.numCoordinates();
  out.states = n;
  Eigen::VectorXd q, u, y, fp(n), fm(n);
  for (size_t k = 0; k < p.times.size(); k += 5) {
    const double t = p.times[k];
    p.reference->calc(t, q, u);
    ode.gridState(static_cast<int>(k), q, u, y);
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n), D(n, n);
    ASSERT_TRUE(ode.calcJacobian(t, y, J)) << "t = " << t;
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(y[j]));
      Eigen::VectorXd yp = y, ym = y;
      yp[j] += h;
      ym[j] -= h;
      ASSERT_TRUE(ode.calcDerivative(t, yp, fp));
      ASSERT_TRUE(ode.calcDerivative(t, ym, fm));
      D.col(j) = (fp - fm) / (2 * h);
    }
    for (int i = 0; i < n; ++i) {
      const double scale = 1 + D.row(i).cwiseAbs().maxCoeff();
      for (int j = 0; j < n; ++j) {
        const double e = std::abs(J(i, j) - D(i, j)) / scale;
        if (j >= 2 * E) {
          out.worstMuscle = std::max(out.worstMuscle, e);
        } else if (e > out.worst) {
          out.worst = e;
          out.row = i;
          out.col = j;
          out.analytic = J(i, j);
          out.differences = D(i, j);
        }
      }
    }
    out.muscleColumns += n - 2 * E;
    ++out.points;
  }
}

TEST(ForwardOde, JacobianMatchesCentralDifferencesOnTheRajagopal18Solution) {
  const std::unique_ptr<InverseCase> c = prepareInverse(test::rajagopal18Preset());
  const InverseSolution s = solveInverse(*c);
  ASSERT_TRUE(s.result.success) << s.result.statusText;
  const ForwardProblem p = makeInverseForwardProblem(*c, s.trajectory);
  ForwardOptions open, tracked;
  tracked.track = true;
  tracked.trackKp = 1000;
  tracked.trackKd = 100;
  for (const ForwardOptions* o : {&open, &tracked}) {
    JacobianError e;
    compare(p, *o, e);
    std::printf(
        "%s: %d states (%d coordinates), %d grid points: worst |J − J_cd| / (1 + row scale) "
        "%.2e in the q, u columns (row %d, column %d: %.9g vs %.9g), %.2e in the muscle "
        "columns\n",
        o->track ? "PD gains 1000,100" : "open loop", e.states, p.numCoordinates(), e.points,
        e.worst, e.row, e.col, e.analytic, e.differences, e.worstMuscle);
    EXPECT_GT(e.muscleColumns, 0);
    // Measured: 2.2e-6 (forward differences of step √ε, CVODES's own) and 1.1e-8 (exact).
    EXPECT_LT(e.worst, 1e-5);
    EXPECT_LT(e.worstMuscle, 1e-7);
  }
}

}  // namespace
}  // namespace musco::testing

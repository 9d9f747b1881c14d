// Static optimization with several threads must give, bit for bit, the one-thread answer: every
// frame is solved on its own (its own workspace), so nothing may depend on which thread solved
// it or on what another thread does at the same time. Stress test on the gait10dof18musc
// reference setup (CustomJoints with spline TransformAxis functions, external loads, a
// CoordinateLimitForce) over every kinematics row of a window, repeated with 2, 4 and 8
// threads; prints the frames that differ per run. Before the fix in
// SimbodyModel::calcInverseDynamics (Simbody's force subsystem shared between threads), 10 to 15
// of the 18 exact-solver runs had frames whose gravity was lost or doubled (b off by m·g).
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>

#include "io/external_loads.hpp"
#include "io/osim_reader.hpp"
#include "io/table_reader.hpp"
#include "model/applied_loads.hpp"
#include "model/simbody_model.hpp"
#include "static_optimization/frame_kinematics.hpp"
#include "static_optimization/static_optimization.hpp"

namespace musco {
namespace {

std::string dataPath(const std::string& file) {
  return std::string(MUSCO_SOURCE_DIR) + "/data/gait10dof18musc/reference/static_optimization/" +
         file;
}

// Whether row i of a and b differ in any bit (a NaN equals only the same NaN: the opensim-ipopt
// mode reports NaN multipliers).
bool rowDiffers(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, Eigen::Index i) {
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    const double x = a(i, j), y = b(i, j);
    if (std::memcmp(&x, &y, sizeof x) != 0) return true;
  }
  return false;
}

bool matrixDiffers(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return true;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    if (rowDiffers(a, b, i)) return true;
  return false;
}

// Frames where any output (controls, forces, limit forces, residuals, b, λ, A, iterations,
// convergence) differs from the reference run.
int differingFrames(const StaticOptimizationResult& r, const StaticOptimizationResult& ref) {
  const Eigen::MatrixXd StaticOptimizationResult::*tables[] = {
      &StaticOptimizationResult::controls,    &StaticOptimizationResult::forces,
      &StaticOptimizationResult::limitForces, &StaticOptimizationResult::residuals,
      &StaticOptimizationResult::netForces,   &StaticOptimizationResult::multipliers};
  for (const auto table : tables)
    if ((r.*table).rows() != (ref.*table).rows() || (r.*table).cols() != (ref.*table).cols())
      return static_cast<int>(ref.times.size());
  int bad = 0;
  for (std::size_t f = 0; f < ref.times.size(); ++f) {
    bool differs = !(r.times[f] == ref.times[f]) || r.iterations[f] != ref.iterations[f] ||
                   r.converged[f] != ref.converged[f] ||
                   matrixDiffers(r.balanceMatrices[f], ref.balanceMatrices[f]);
    for (const auto table : tables)
      differs = differs || rowDiffers(r.*table, ref.*table, static_cast<Eigen::Index>(f));
    bad += differs;
  }
  return bad;
}

void expectThreadsMatchOneThread(StaticOptimizationSolver solver, double t1, int repetitions) {
  const ModelSpec spec = readOsim(dataPath("subject01_adjusted_spring.osim"));
  const SimbodyModel model(spec);
  const StaticOptimizationKinematics kinematics(
      readTable(dataPath("walk_subject01_Kinematics_q.sto")), spec);
  const AppliedLoads loads(readExternalLoads(dataPath("externalForces.xml")), spec);
  const std::vector<int> rows = kinematics.selectFrames(0.5, t1, 1);
  StaticOptimizationOptions options;
  options.solver = solver;
  options.threads = 1;
  const StaticOptimizationResult reference =
      solveStaticOptimization(model, kinematics, &loads, rows, options);
  ASSERT_EQ(reference.threads, 1);
  int runs = 0, failedRuns = 0, failedFrames = 0;
  for (int rep = 0; rep < repetitions; ++rep)
    for (int threads : {2, 4, 8}) {
      options.threads = threads;
      const StaticOptimizationResult r =
          solveStaticOptimization(model, kinematics, &loads, rows, options);
      EXPECT_EQ(r.threads, threads);
      const int bad = differingFrames(r, reference);
      ++runs;
      failedRuns += bad > 0;
      failedFrames += bad;
      if (bad) std::cout << "  " << threads << " threads: " << bad << " frame(s) differ\n";
    }
  std::cout << "static optimization on " << rows.size() << " frames: " << failedRuns << " of "
            << runs << " runs on 2, 4 or 8 threads differ from the 1-thread run (" << failedFrames
            << " frames in all)\n";
  EXPECT_EQ(failedRuns, 0);
}

TEST(StaticOptimizationThreads, ExactSolverBitIdenticalToOneThread) {
  expectThreadsMatchOneThread(StaticOptimizationSolver::Exact, 1.3, 6);  // 820 frames
}

// Also covers the mass matrix (inverse dynamics at shifted accelerations) of this mode.
TEST(StaticOptimizationThreads, OpenSimIpoptSolverBitIdenticalToOneThread) {
  expectThreadsMatchOneThread(StaticOptimizationSolver::OpenSimIpopt, 0.56, 1);  // 61 frames
}

}  // namespace
}  // namespace musco

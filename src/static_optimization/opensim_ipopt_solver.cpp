#include "static_optimization/opensim_ipopt_solver.hpp"

#include <SimTKmath.h>
#include <dlfcn.h>
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

#include "common/error.hpp"
#include "static_optimization/effort_solver.hpp"

namespace musco {
namespace {

// One solve at a time across threads: nothing documents SimTKmath's bundled Ipopt as
// reentrant, and this mode is for agreement with OpenSim, not speed (the rest of a frame —
// inverse dynamics, geometry, F̂, A — stays parallel).
std::mutex& solveMutex() {
  static std::mutex m;
  return m;
}

// libSimTKmath calls its bundled Ipopt through the exported C names (CreateIpoptProblem,
// IpoptSolve, …), which Debian's libipopt (used by musco_nlp through its C++ API) exports too:
// whichever library the loader sees first answers the call (platform.md trap 2). Only
// SimTKmath's own copy is OpenSim's optimizer, so refuse to run with the other one.
void requireSimTKIpopt() {
  static const std::string failure = [] {
    void* symbol = dlsym(RTLD_DEFAULT, "IpoptSolve");
    Dl_info info{};
    if (!symbol || !dladdr(symbol, &info) || !info.dli_fname)
      return std::string("cannot locate the IpoptSolve symbol");
    if (!std::strstr(info.dli_fname, "SimTKmath"))
      return fmt::format(
          "IpoptSolve resolves to {} instead of libSimTKmath's bundled Ipopt (link SimTKmath "
          "before libipopt)",
          info.dli_fname);
    return std::string();
  }();
  if (!failure.empty()) throw Error("static optimization (opensim-ipopt): " + failure);
}

// OpenSim's StaticOptimizationTarget with its linear constraints A x − b = 0 (constant
// Jacobian A) and the analytic gradient p|x|^{p−1} sgn(x).
class EffortSystem : public SimTK::OptimizerSystem {
 public:
  EffortSystem(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lower,
               const Eigen::VectorXd& upper, double exponent)
      : SimTK::OptimizerSystem(static_cast<int>(A.cols())), A_(A), b_(b), p_(exponent) {
    setNumEqualityConstraints(static_cast<int>(A.rows()));
    const int n = static_cast<int>(A.cols());
    SimTK::Vector l(n), u(n);
    for (int j = 0; j < n; ++j) {
      l[j] = std::isfinite(lower[j]) ? lower[j] : -SimTK::Infinity;
      u[j] = std::isfinite(upper[j]) ? upper[j] : SimTK::Infinity;
    }
    setParameterLimits(l, u);
  }

  int objectiveFunc(const SimTK::Vector& x, bool, SimTK::Real& f) const override {
    f = 0.0;
    for (int j = 0; j < x.size(); ++j) f += calcEffort(x[j], p_);
    return 0;
  }

  int gradientFunc(const SimTK::Vector& x, bool, SimTK::Vector& g) const override {
    ++gradientCalls_;
    for (int j = 0; j < x.size(); ++j) g[j] = calcEffortSlope(x[j]);
    return 0;
  }

  int constraintFunc(const SimTK::Vector& x, bool, SimTK::Vector& c) const override {
    for (int i = 0; i < A_.rows(); ++i) {
      double s = -b_[i];
      for (int j = 0; j < A_.cols(); ++j) s += A_(i, j) * x[j];
      c[i] = s;
    }
    return 0;
  }

  int constraintJacobian(const SimTK::Vector&, bool, SimTK::Matrix& J) const override {
    for (int i = 0; i < A_.rows(); ++i)
      for (int j = 0; j < A_.cols(); ++j) J(i, j) = A_(i, j);
    return 0;
  }

  double calcEffortSlope(double x) const {
    const double ax = std::abs(x);
    const double slope = p_ == 2.0 ? 2.0 * ax : p_ * std::pow(ax, p_ - 1.0);
    return x < 0 ? -slope : slope;
  }

  int gradientCalls() const { return gradientCalls_; }

 private:
  const Eigen::MatrixXd& A_;
  const Eigen::VectorXd& b_;
  const double p_;
  mutable int gradientCalls_ = 0;
};

}  // namespace

struct OpenSimIpoptSolver::Impl {
  OpenSimIpoptOptions options;
};

OpenSimIpoptSolver::OpenSimIpoptSolver(const OpenSimIpoptOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.exponent > 1.0))
    throw Error(
        fmt::format("OpenSimIpoptSolver: the exponent must be > 1, got {}", options.exponent));
  requireSimTKIpopt();
  impl_->options = options;
}

OpenSimIpoptSolver::~OpenSimIpoptSolver() = default;

OpenSimIpoptStatus OpenSimIpoptSolver::solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                             const Eigen::VectorXd& lower,
                                             const Eigen::VectorXd& upper, Eigen::VectorXd& x,
                                             Eigen::VectorXd& lambda) {
  const Eigen::Index E = A.rows(), n = A.cols();
  if (b.size() != E || lower.size() != n || upper.size() != n)
    throw Error("OpenSimIpoptSolver: sizes of A, b and the bounds disagree");
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(lower[j] <= upper[j]))
      throw Error(
          fmt::format("OpenSimIpoptSolver: lower bound above upper bound for variable {}", j));
  const OpenSimIpoptOptions& o = impl_->options;
  const EffortSystem system(A, b, lower, upper, o.exponent);
  SimTK::Vector parameters(static_cast<int>(n), 0.0);  // OpenSim: _parameters = 0
  OpenSimIpoptStatus result;
  {
    std::lock_guard<std::mutex> lock(solveMutex());
    const auto start = std::chrono::steady_clock::now();
    // A new optimizer per frame, set up line by line as StaticOptimization::record does.
    SimTK::Optimizer optimizer(system, SimTK::InteriorPoint);
    optimizer.setDiagnosticsLevel(o.printLevel);
    optimizer.setConvergenceTolerance(o.convergenceTolerance);
    optimizer.setConstraintTolerance(o.constraintTolerance);
    optimizer.setMaxIterations(o.maxIterations);
    optimizer.useNumericalGradient(false);
    optimizer.useNumericalJacobian(false);
    optimizer.setLimitedMemoryHistory(o.limitedMemoryHistory);
    optimizer.setAdvancedBoolOption("warm_start", true);
    optimizer.setAdvancedRealOption("obj_scaling_factor", 1);
    optimizer.setAdvancedRealOption("nlp_scaling_max_gradient", 1);
    try {
      optimizer.optimize(parameters);
      result.converged = true;
      result.statusText = "Solve_Succeeded or Solved_To_Acceptable_Level";
    } catch (const std::exception& e) {
      // OpenSim records the last iterate anyway (with a warning). SimTK's message spans lines.
      for (const char* c = e.what(); *c; ++c)
        if (*c != '\n')
          result.statusText += *c;
        else if (!result.statusText.empty() && result.statusText.back() != ' ')
          result.statusText += ' ';
      // "SimTK Exception thrown at InteriorPointOptimizer.cpp:264: Optimizer failed: Ipopt: …"
      const std::size_t what = result.statusText.find("Optimizer failed: ");
      if (what != std::string::npos) result.statusText.erase(0, what + 18);
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  x.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) x[j] = parameters[static_cast<int>(j)];
  // Ipopt evaluates the gradient once per accepted iterate, the start included.
  result.iterations = std::max(0, system.gradientCalls() - 1);
  // SimTK::Optimizer keeps the multipliers to itself.
  lambda.setConstant(E, std::numeric_limits<double>::quiet_NaN());
  for (Eigen::Index j = 0; j < n; ++j) result.objective += calcEffort(x[j], o.exponent);
  return result;
}

}  // namespace musco

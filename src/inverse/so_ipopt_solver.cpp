#include "inverse/so_ipopt_solver.hpp"

#include <fmt/format.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include "common/error.hpp"
#include "inverse/so_effort_solver.hpp"

namespace musco {
namespace {

// Debian's sequential MUMPS keeps module-level state (dmumps_load.F): two solves at once abort
// ("PB allocation in DMUMPS_LOAD_INIT"). Ipopt runs one frame at a time; the rest of a frame
// (inverse dynamics, geometry, F̂, A) stays parallel.
std::mutex& mumpsMutex() {
  static std::mutex m;
  return m;
}

// Ipopt's nlp_lower/upper_bound_inf: bounds beyond ±1e19 are absent.
constexpr double kInfiniteBound = 2e19;

const char* statusText(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown Ipopt status";
}

void require(bool accepted, const char* name) {
  if (!accepted) throw Error(fmt::format("Ipopt rejected option '{}'", name));
}

// min Σ|x|^p s.t. A x − b = 0, l ≤ x ≤ u; dense constant Jacobian, no Hessian (L-BFGS).
class EffortTnlp : public Ipopt::TNLP {
 public:
  EffortTnlp(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& lower,
             const Eigen::VectorXd& upper, double exponent, Eigen::VectorXd& x,
             Eigen::VectorXd& lambda)
      : A_(A), b_(b), lower_(lower), upper_(upper), p_(exponent), x_(x), lambda_(lambda) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnzJacobian,
                    Ipopt::Index& nnzHessian, IndexStyleEnum& style) override {
    n = static_cast<Ipopt::Index>(A_.cols());
    m = static_cast<Ipopt::Index>(A_.rows());
    nnzJacobian = n * m;
    nnzHessian = 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index m,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    for (Ipopt::Index j = 0; j < n; ++j) {
      xl[j] = std::isfinite(lower_[j]) ? lower_[j] : -kInfiniteBound;
      xu[j] = std::isfinite(upper_[j]) ? upper_[j] : kInfiniteBound;
    }
    for (Ipopt::Index i = 0; i < m; ++i) gl[i] = gu[i] = 0.0;
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool initX, Ipopt::Number* x, bool initZ, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool initLambda, Ipopt::Number*) override {
    if (initZ || initLambda) return false;  // cold start only, as a new SimTK::Optimizer
    if (initX)
      for (Ipopt::Index j = 0; j < n; ++j) x[j] = 0.0;  // OpenSim: _parameters = 0
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.0;
    for (Ipopt::Index j = 0; j < n; ++j) f += calcEffort(x[j], p_);
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    for (Ipopt::Index j = 0; j < n; ++j) {
      const double ax = std::abs(x[j]);
      const double slope = p_ == 2.0 ? 2.0 * ax : p_ * std::pow(ax, p_ - 1.0);
      g[j] = x[j] < 0 ? -slope : slope;
    }
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    Eigen::Map<Eigen::VectorXd>(g, m).noalias() = A_ * Eigen::Map<const Eigen::VectorXd>(x, n) - b_;
    return true;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    Ipopt::Index k = 0;
    for (Ipopt::Index i = 0; i < m; ++i)
      for (Ipopt::Index j = 0; j < n; ++j, ++k) {
        if (values)
          values[k] = A_(i, j);
        else
          rows[k] = i, cols[k] = j;
      }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    lambda_ = -Eigen::Map<const Eigen::VectorXd>(lambda, m);
    finalized_ = true;
  }

  bool finalized() const { return finalized_; }

 private:
  const Eigen::MatrixXd& A_;
  const Eigen::VectorXd& b_;
  const Eigen::VectorXd& lower_;
  const Eigen::VectorXd& upper_;
  const double p_;
  Eigen::VectorXd& x_;
  Eigen::VectorXd& lambda_;
  bool finalized_ = false;
};

}  // namespace

struct OpenSimIpoptSolver::Impl {
  OpenSimIpoptOptions options;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

OpenSimIpoptSolver::OpenSimIpoptSolver(const OpenSimIpoptOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!(options.exponent > 1.0))
    throw Error(
        fmt::format("OpenSimIpoptSolver: the exponent must be > 1, got {}", options.exponent));
  impl_->options = options;
  // Constructed directly, not through IpoptApplicationFactory (a C name libSimTKmath exports).
  impl_->app = new Ipopt::IpoptApplication();
  Ipopt::SmartPtr<Ipopt::OptionsList> o = impl_->app->Options();
  o->SetStringValue("sb", "yes");  // no banner; absent in some builds, so not required
  const double tol = options.convergenceTolerance, ctol = options.constraintTolerance;
  require(o->SetNumericValue("tol", tol), "tol");
  require(o->SetNumericValue("dual_inf_tol", tol), "dual_inf_tol");
  require(o->SetNumericValue("compl_inf_tol", tol), "compl_inf_tol");
  require(o->SetNumericValue("constr_viol_tol", ctol), "constr_viol_tol");
  require(o->SetNumericValue("acceptable_tol", tol), "acceptable_tol");
  require(o->SetNumericValue("acceptable_dual_inf_tol", tol), "acceptable_dual_inf_tol");
  require(o->SetNumericValue("acceptable_compl_inf_tol", tol), "acceptable_compl_inf_tol");
  require(o->SetNumericValue("acceptable_constr_viol_tol", ctol), "acceptable_constr_viol_tol");
  require(o->SetStringValue("mu_strategy", "adaptive"), "mu_strategy");
  require(o->SetIntegerValue("max_iter", options.maxIterations), "max_iter");
  require(o->SetStringValue("hessian_approximation", "limited-memory"), "hessian_approximation");
  require(o->SetIntegerValue("limited_memory_max_history", options.limitedMemoryHistory),
          "limited_memory_max_history");
  require(o->SetNumericValue("obj_scaling_factor", 1.0), "obj_scaling_factor");
  require(o->SetNumericValue("nlp_scaling_max_gradient", 1.0), "nlp_scaling_max_gradient");
  require(o->SetIntegerValue("print_level", options.printLevel), "print_level");
  // "": never read an ipopt.opt from the working directory (it would override OpenSim's
  // settings).
  const Ipopt::ApplicationReturnStatus init = impl_->app->Initialize(std::string());
  if (init != Ipopt::Solve_Succeeded)
    throw Error(fmt::format("Ipopt failed to initialise ({})", statusText(init)));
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
  x.setZero(n);
  lambda.setZero(E);
  Ipopt::SmartPtr<EffortTnlp> nlp =
      new EffortTnlp(A, b, lower, upper, impl_->options.exponent, x, lambda);
  OpenSimIpoptStatus result;
  Ipopt::ApplicationReturnStatus status;
  {
    std::lock_guard<std::mutex> lock(mumpsMutex());
    const auto start = std::chrono::steady_clock::now();
    status = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(nlp)));
    if (Ipopt::IsValid(impl_->app->Statistics()))
      result.iterations = impl_->app->Statistics()->IterationCount();
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  result.converged =
      status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  result.statusText = statusText(status);
  for (Eigen::Index j = 0; j < n; ++j)
    result.objective += calcEffort(x[j], impl_->options.exponent);
  return result;
}

}  // namespace musco

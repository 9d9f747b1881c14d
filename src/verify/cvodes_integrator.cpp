#include "verify/cvodes_integrator.hpp"

#include <cvodes/cvodes.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "verify/sundials_support.hpp"

namespace musco {

struct CvodesIntegrator::Impl {
  const ExplicitOdeSystem& system;
  IntegratorTolerances tolerances;
  int n;
  internal::DenseWorkspace work;  // context, y, dense matrix and linear solver
  N_Vector y = nullptr;           // owned by work
  void* memory = nullptr;
  double time = 0;
  Eigen::VectorXd state;
  std::string failure, lastMessage, callbackError;
  IntegratorStatistics previous;  // counters of earlier initialize() calls

  Impl(const ExplicitOdeSystem& s, const IntegratorTolerances& t)
      : system(s), tolerances(t), n(s.numStates()) {}
  ~Impl() { release(); }
  void release() {
    if (memory) CVodeFree(&memory);
    memory = nullptr;
    work.release();
    y = nullptr;
  }
  IntegratorStatistics current() const {
    static constexpr internal::StatisticsGetters getters{CVodeGetNumSteps,
                                                         CVodeGetNumRhsEvals,
                                                         CVodeGetNumJacEvals,
                                                         CVodeGetNumLinRhsEvals,
                                                         CVodeGetNumErrTestFails,
                                                         CVodeGetNumNonlinSolvIters,
                                                         CVodeGetNumNonlinSolvConvFails};
    return internal::readStatistics(memory, getters);
  }
};

namespace {

using Impl = CvodesIntegrator::Impl;

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* impl = static_cast<Impl*>(data);
  return internal::guardedCallback(impl->callbackError, [&] {
    Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), impl->n);
    Eigen::Map<Eigen::VectorXd> dv(N_VGetArrayPointer(ydot), impl->n);
    return impl->system.calcDerivative(t, yv, dv) && dv.allFinite();
  });
}

int jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector,
             N_Vector) {
  auto* impl = static_cast<Impl*>(data);
  return internal::guardedCallback(impl->callbackError, [&] {
    Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), impl->n);
    // SUNDIALS dense matrices are column-major with leading dimension = rows.
    Eigen::Map<Eigen::MatrixXd> jm(SUNDenseMatrix_Data(J), impl->n, impl->n);
    jm.setZero();
    return impl->system.calcJacobian(t, yv, jm) && jm.allFinite();
  });
}

void check(int flag, const char* call) { internal::checkFlag("CVODES", flag, call); }

}  // namespace

CvodesIntegrator::CvodesIntegrator(const ExplicitOdeSystem& system,
                                   const IntegratorTolerances& tolerances)
    : impl_(std::make_unique<Impl>(system, tolerances)) {
  if (impl_->n <= 0) throw Error("CVODES: the system has no states");
  impl_->state = Eigen::VectorXd::Zero(impl_->n);
}

CvodesIntegrator::~CvodesIntegrator() = default;

void CvodesIntegrator::initialize(double t0, const Eigen::VectorXd& y0) {
  Impl& m = *impl_;
  if (y0.size() != m.n)
    throw Error(fmt::format("CVODES: initial state has {} entries, the system {}", y0.size(), m.n));
  m.previous += m.current();
  m.release();
  m.work.create("CVODES");
  m.y = m.work.newVector(y0);
  m.memory = CVodeCreate(CV_BDF, m.work.context());
  if (!m.memory) throw Error("CVODES: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(m.memory, internal::keepErrorMessage, &m.lastMessage),
        "CVodeSetErrHandlerFn");
  check(CVodeInit(m.memory, rhs, t0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.memory, &m), "CVodeSetUserData");
  check(CVodeSStolerances(m.memory, m.tolerances.relative, m.tolerances.absolute),
        "CVodeSStolerances");
  m.work.createDenseSolver(m.y, m.n);
  check(CVodeSetLinearSolver(m.memory, m.work.solver(), m.work.matrix()), "CVodeSetLinearSolver");
  check(CVodeSetJacFn(m.memory, jacobian), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(m.memory, m.tolerances.maxSteps), "CVodeSetMaxNumSteps");
  if (m.tolerances.maxStepSize > 0)
    check(CVodeSetMaxStep(m.memory, m.tolerances.maxStepSize), "CVodeSetMaxStep");
  m.time = t0;
  m.state = y0;
  m.failure.clear();
}

bool CvodesIntegrator::advanceTo(double t) {
  Impl& m = *impl_;
  internal::checkAdvance("CVODES", m.memory, t, m.time);
  check(CVodeSetStopTime(m.memory, t), "CVodeSetStopTime");
  sunrealtype reached = m.time;
  m.callbackError.clear();
  const int flag = CVode(m.memory, t, m.y, &reached, CV_NORMAL);
  m.time = reached;
  for (int i = 0; i < m.n; ++i) m.state[i] = NV_Ith_S(m.y, i);
  if (flag < 0) {
    m.failure = internal::describeFailure("CVODES", reached, CVodeGetReturnFlagName(flag),
                                          m.lastMessage, m.callbackError);
    return false;
  }
  return true;
}

double CvodesIntegrator::getTime() const { return impl_->time; }
const Eigen::VectorXd& CvodesIntegrator::getState() const { return impl_->state; }
const std::string& CvodesIntegrator::getFailure() const { return impl_->failure; }

IntegratorStatistics CvodesIntegrator::getStatistics() const {
  IntegratorStatistics s = impl_->previous;
  s += impl_->current();
  return s;
}

}  // namespace musco

#include "verify/idas_integrator.hpp"

#include <fmt/format.h>
#include <idas/idas.h>
#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "verify/sundials_support.hpp"

namespace musco {

struct IdasIntegrator::Impl {
  const ImplicitDaeSystem& system;
  IntegratorTolerances tolerances;
  int n;
  internal::DenseWorkspace work;                     // context, vectors, dense matrix and solver
  N_Vector y = nullptr, yp = nullptr, id = nullptr;  // owned by work
  void* memory = nullptr;
  double time = 0;
  Eigen::VectorXd state, derivative;
  std::string failure, lastMessage, callbackError;
  IntegratorStatistics previous;

  Impl(const ImplicitDaeSystem& s, const IntegratorTolerances& t)
      : system(s), tolerances(t), n(s.numStates()) {}
  ~Impl() { release(); }
  void release() {
    if (memory) IDAFree(&memory);
    memory = nullptr;
    work.release();
    y = yp = id = nullptr;
  }
  IntegratorStatistics current() const {
    static constexpr internal::StatisticsGetters getters{IDAGetNumSteps,
                                                         IDAGetNumResEvals,
                                                         IDAGetNumJacEvals,
                                                         IDAGetNumLinResEvals,
                                                         IDAGetNumErrTestFails,
                                                         IDAGetNumNonlinSolvIters,
                                                         IDAGetNumNonlinSolvConvFails};
    return internal::readStatistics(memory, getters);
  }
};

namespace {

using Impl = IdasIntegrator::Impl;

int residual(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void* data) {
  auto* impl = static_cast<Impl*>(data);
  return internal::guardedCallback(impl->callbackError, [&] {
    Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), impl->n);
    Eigen::Map<const Eigen::VectorXd> pv(N_VGetArrayPointer(yp), impl->n);
    Eigen::Map<Eigen::VectorXd> rv(N_VGetArrayPointer(r), impl->n);
    return impl->system.calcResidual(t, yv, pv, rv) && rv.allFinite();
  });
}

int jacobian(sunrealtype t, sunrealtype cj, N_Vector y, N_Vector yp, N_Vector, SUNMatrix J,
             void* data, N_Vector, N_Vector, N_Vector) {
  auto* impl = static_cast<Impl*>(data);
  return internal::guardedCallback(impl->callbackError, [&] {
    Eigen::Map<const Eigen::VectorXd> yv(N_VGetArrayPointer(y), impl->n);
    Eigen::Map<const Eigen::VectorXd> pv(N_VGetArrayPointer(yp), impl->n);
    Eigen::Map<Eigen::MatrixXd> jm(SUNDenseMatrix_Data(J), impl->n, impl->n);
    jm.setZero();
    return impl->system.calcJacobian(t, cj, yv, pv, jm) && jm.allFinite();
  });
}

void check(int flag, const char* call) { internal::checkFlag("IDAS", flag, call); }

}  // namespace

IdasIntegrator::IdasIntegrator(const ImplicitDaeSystem& system,
                               const IntegratorTolerances& tolerances)
    : impl_(std::make_unique<Impl>(system, tolerances)) {
  if (impl_->n <= 0) throw Error("IDAS: the system has no states");
  impl_->state = Eigen::VectorXd::Zero(impl_->n);
  impl_->derivative = Eigen::VectorXd::Zero(impl_->n);
}

IdasIntegrator::~IdasIntegrator() = default;

double IdasIntegrator::initialize(double t0, const Eigen::VectorXd& y0,
                                  const Eigen::VectorXd& ydot0) {
  Impl& m = *impl_;
  if (y0.size() != m.n || ydot0.size() != m.n)
    throw Error(fmt::format("IDAS: initial state has {} and {} entries, the system {}", y0.size(),
                            ydot0.size(), m.n));
  Eigen::VectorXd r(m.n);
  if (!m.system.calcResidual(t0, y0, ydot0, r) || !r.allFinite())
    throw Error(fmt::format("IDAS: the residual cannot be evaluated at t0 = {}", t0));
  m.previous += m.current();
  m.release();
  m.work.create("IDAS");
  m.y = m.work.newVector(y0);
  m.yp = m.work.newVector(ydot0);
  m.id = m.work.newVector(Eigen::VectorXd::Ones(m.n));  // every component differential
  m.memory = IDACreate(m.work.context());
  if (!m.memory) throw Error("IDAS: IDACreate failed");
  check(IDASetErrHandlerFn(m.memory, internal::keepErrorMessage, &m.lastMessage),
        "IDASetErrHandlerFn");
  check(IDAInit(m.memory, residual, t0, m.y, m.yp), "IDAInit");
  check(IDASetUserData(m.memory, &m), "IDASetUserData");
  check(IDASStolerances(m.memory, m.tolerances.relative, m.tolerances.absolute), "IDASStolerances");
  check(IDASetId(m.memory, m.id), "IDASetId");
  m.work.createDenseSolver(m.y, m.n);
  check(IDASetLinearSolver(m.memory, m.work.solver(), m.work.matrix()), "IDASetLinearSolver");
  check(IDASetJacFn(m.memory, jacobian), "IDASetJacFn");
  check(IDASetMaxNumSteps(m.memory, m.tolerances.maxSteps), "IDASetMaxNumSteps");
  if (m.tolerances.maxStepSize > 0)
    check(IDASetMaxStep(m.memory, m.tolerances.maxStepSize), "IDASetMaxStep");
  m.time = t0;
  m.state = y0;
  m.derivative = ydot0;
  m.failure.clear();
  return r.lpNorm<Eigen::Infinity>();
}

bool IdasIntegrator::advanceTo(double t) {
  Impl& m = *impl_;
  internal::checkAdvance("IDAS", m.memory, t, m.time);
  check(IDASetStopTime(m.memory, t), "IDASetStopTime");
  sunrealtype reached = m.time;
  m.callbackError.clear();
  const int flag = IDASolve(m.memory, t, &reached, m.y, m.yp, IDA_NORMAL);
  m.time = reached;
  for (int i = 0; i < m.n; ++i) {
    m.state[i] = NV_Ith_S(m.y, i);
    m.derivative[i] = NV_Ith_S(m.yp, i);
  }
  if (flag < 0) {
    m.failure = internal::describeFailure("IDAS", reached, IDAGetReturnFlagName(flag),
                                          m.lastMessage, m.callbackError);
    return false;
  }
  return true;
}

double IdasIntegrator::getTime() const { return impl_->time; }
const Eigen::VectorXd& IdasIntegrator::getState() const { return impl_->state; }
const Eigen::VectorXd& IdasIntegrator::getStateDerivative() const { return impl_->derivative; }
const std::string& IdasIntegrator::getFailure() const { return impl_->failure; }

IntegratorStatistics IdasIntegrator::getStatistics() const {
  IntegratorStatistics s = impl_->previous;
  s += impl_->current();
  return s;
}

}  // namespace musco

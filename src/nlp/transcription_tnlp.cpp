#include "nlp/transcription_tnlp.hpp"

#include <algorithm>
#include <cmath>

#include "common/log.hpp"

namespace musco::internal {

namespace {
constexpr double kInfinity = 1e20;
void finiteBounds(double* v, int n) {
  for (int k = 0; k < n; ++k) v[k] = std::clamp(v[k], -kInfinity, kInfinity);
}
}  // namespace

TranscriptionTnlp::TranscriptionTnlp(const Transcription& transcription,
                                     const Eigen::VectorXd& guess, bool progress,
                                     SolveResult& result)
    : transcription_(transcription),
      ws_(transcription.createWorkspace()),
      guess_(guess),
      progress_(progress),
      result_(result) {}

template <typename F>
bool TranscriptionTnlp::guarded(F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    warning("NLP evaluation failed: {}", e.what());
    return false;
  }
}

bool TranscriptionTnlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                                     Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = transcription_.numVariables();
  m = transcription_.numConstraints();
  nnz_jac_g = transcription_.numJacobianNonzeros();
  nnz_h_lag = transcription_.numHessianNonzeros();
  index_style = C_STYLE;
  return true;
}

bool TranscriptionTnlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                        Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  transcription_.getVariableBounds(x_l, x_u);
  transcription_.getConstraintBounds(g_l, g_u);
  finiteBounds(x_l, n);
  finiteBounds(x_u, n);
  finiteBounds(g_l, m);
  finiteBounds(g_u, m);
  return true;
}

bool TranscriptionTnlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x,
                                           bool init_z, Ipopt::Number*, Ipopt::Number*,
                                           Ipopt::Index, bool init_lambda, Ipopt::Number*) {
  if (init_z || init_lambda) return false;  // only a primal warm start is offered
  if (init_x) std::copy(guess_.data(), guess_.data() + n, x);
  return true;
}

bool TranscriptionTnlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool,
                               Ipopt::Number& obj_value) {
  return guarded([&] { obj_value = transcription_.calcObjective(ws_, x); });
}

bool TranscriptionTnlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool,
                                    Ipopt::Number* grad_f) {
  return guarded([&] { transcription_.calcGradient(ws_, x, grad_f); });
}

bool TranscriptionTnlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                               Ipopt::Number* g) {
  return guarded([&] { transcription_.calcConstraints(ws_, x, g); });
}

bool TranscriptionTnlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index,
                                   Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                                   Ipopt::Number* values) {
  if (!values) {
    std::copy(transcription_.getJacobianRows().begin(), transcription_.getJacobianRows().end(),
              iRow);
    std::copy(transcription_.getJacobianCols().begin(), transcription_.getJacobianCols().end(),
              jCol);
    return true;
  }
  return guarded([&] { transcription_.calcJacobian(ws_, x, values); });
}

bool TranscriptionTnlp::eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
                               Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                               Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  if (!values) {
    std::copy(transcription_.getHessianRows().begin(), transcription_.getHessianRows().end(), iRow);
    std::copy(transcription_.getHessianCols().begin(), transcription_.getHessianCols().end(), jCol);
    return true;
  }
  return guarded([&] { transcription_.calcHessian(ws_, x, obj_factor, lambda, values); });
}

bool TranscriptionTnlp::intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter,
                                              Ipopt::Number obj_value, Ipopt::Number inf_pr,
                                              Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number,
                                              Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                              Ipopt::Index, const Ipopt::IpoptData*,
                                              Ipopt::IpoptCalculatedQuantities*) {
  result_.iterations = iter;
  result_.primalInfeasibility = inf_pr;
  result_.dualInfeasibility = inf_du;
  // Once per iteration, not per evaluation: the one growing allocation of a solve.
  result_.history.push_back(
      {iter, mode == Ipopt::RestorationPhaseMode, obj_value, inf_pr, inf_du, mu});
  if (progress_)
    progress("iter {:4d}{} objective {:.8e}  inf_pr {:.2e}  inf_du {:.2e}  lg(mu) {:.1f}", iter,
             mode == Ipopt::RestorationPhaseMode ? "r" : " ", obj_value, inf_pr, inf_du,
             std::log10(mu));
  if (deadline_ && std::chrono::steady_clock::now() >= *deadline_) {
    deadlinePassed_ = true;
    return false;  // Ipopt stops with User_Requested_Stop at this iterate
  }
  if (onIteration_ && *onIteration_)
    return (*onIteration_)(
        {iter, mode == Ipopt::RestorationPhaseMode, obj_value, inf_pr, inf_du, mu});
  return true;
}

void TranscriptionTnlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n,
                                          const Ipopt::Number* x, const Ipopt::Number*,
                                          const Ipopt::Number*, Ipopt::Index m,
                                          const Ipopt::Number*, const Ipopt::Number* lambda,
                                          Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                          Ipopt::IpoptCalculatedQuantities*) {
  if (x) result_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
  if (lambda) result_.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
  result_.objective = obj_value;
}

}  // namespace musco::internal

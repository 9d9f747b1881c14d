#pragma once
// internal: the Ipopt::TNLP view of a Transcription. Every callback forwards to the
// transcription with a workspace created once; nothing allocates in the callbacks. Infinite
// bounds become ±1e20 (Ipopt treats |bound| ≥ 1e19 as none). Exceptions thrown by problem
// functions are caught (Ipopt cannot propagate them) and make the callback return false.
#include <IpTNLP.hpp>
#include <chrono>
#include <optional>

#include "nlp/ipopt_solver.hpp"
#include "nlp/solve_result.hpp"
#include "transcription/transcription.hpp"

namespace musco::internal {

class TranscriptionTnlp : public Ipopt::TNLP {
 public:
  TranscriptionTnlp(const Transcription& transcription, const Eigen::VectorXd& guess, bool progress,
                    SolveResult& result);
  /// Stop (intermediate_callback returns false) once this time has passed.
  void setDeadline(std::chrono::steady_clock::time_point deadline) { deadline_ = deadline; }
  bool deadlinePassed() const { return deadlinePassed_; }
  /// Called after every iteration; false stops Ipopt (User_Requested_Stop). Not owned.
  void setIterationCallback(const IterationCallback* callback) { onIteration_ = callback; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  template <typename F>
  bool guarded(F&& f);

  const Transcription& transcription_;
  Transcription::Workspace ws_;
  const Eigen::VectorXd& guess_;
  bool progress_;
  SolveResult& result_;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  bool deadlinePassed_ = false;
  const IterationCallback* onIteration_ = nullptr;
};

}  // namespace musco::internal

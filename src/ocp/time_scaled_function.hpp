#pragma once
// A dynamics or cost integrand of a problem whose final time is free, on the mesh of the guess
// t_f,ref (ocp/ocp_problem.hpp, setFreeFinalTime). With τ = (t − t_0)/(t_f − t_0), every
// stencil's h and every quadrature weight is proportional to t_f − t_0; the transcription keeps
// those of t_f,ref and scales the functions instead:
//   y(z) = s(z)·f(z),   s = (z_c − t_0) / (t_f,ref − t_0),   z_c = t_f (the "final_time" column)
//   ∂y_r/∂z_j = s ∂f_r/∂z_j  (j ≠ c),     ∂y_r/∂z_c = f_r / (t_f,ref − t_0)
//   ∇²(Σ_r w_r y_r) = s Σ_r w_r ∇²f_r + (1/(t_f,ref − t_0)) Σ_r w_r (e_c ∇f_rᵀ + ∇f_r e_cᵀ)
// f must not depend on z_c (checked) nor on time (the caller checks dependsOnTime). Sizes:
// those of f. Evaluation buffers are per thread (thread_local), grown once.
#include <memory>

#include "ocp/ocp_function.hpp"

namespace musco {

class TimeScaledFunction : public OcpFunction {
 public:
  TimeScaledFunction(std::shared_ptr<const OcpFunction> inner, int finalTimeColumn,
                     double initialTime, double referenceFinalTime);

  bool dependsOnTime() const override { return false; }
  std::string getOutputName(int i) const override { return inner_->getOutputName(i); }
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  double scale(const double* z) const { return (z[column_] - t0_) / reference_; }

  std::shared_ptr<const OcpFunction> inner_;
  int column_;
  double t0_, reference_;  // reference_ = t_f,ref − t_0
  // Hessian entries: the inner's (scaled) at innerHessian_[n], and for each inner Jacobian
  // entry n the position of its cross term (max(c, j), min(c, j)).
  std::vector<int> innerHessian_, crossHessian_;
};

}  // namespace musco

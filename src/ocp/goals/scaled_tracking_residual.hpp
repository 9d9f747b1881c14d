#pragma once
// The residual of tracking a reference known up to a scale factor that is itself a variable
// (Moco's MocoControlTrackingGoal with scale factors, exampleEMGTracking: the EMG envelope is
// normalised to its peak, so the excitation follows it only up to an unknown gain s):
//   r_j(z; k) = z_{c_j} − z_{p_j} ρ_j(t_k),           j = 0..m−1,
//   ∂r_j/∂z_{c_j} = 1,   ∂r_j/∂z_{p_j} = −ρ_j(t_k),   ∇²r_j = 0   (bilinear in (z_c, z_p)
//                                                               with ρ fixed: no Hessian)
// at grid point k, with c_j the tracked column (an excitation), p_j the column of its scale
// factor (a parameter; several rows may share one) and ρ_j the reference at the grid's times,
// given as a G × m matrix (row k = grid point k, Hermite–Simpson midpoints included). Its cost
// form ∫ Σ_j w_j r_j² dt is SquaredResidual(residual, w) (ocp/squared_residual.hpp), whose
// Hessian 2ω Σ_j w_j ∇r_j ∇r_jᵀ then holds the (c, c), (p, c) and (p, p) entries; its bound
// form is the path constraint −b ≤ r_j ≤ b. Depends on the grid index (time).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ocp/ocp_function.hpp"

namespace musco {

class ScaledTrackingResidual : public OcpFunction {
 public:
  /// `columns`, `scaleColumns` (m each; a tracked column may not be a scale column) and
  /// `reference` (G × m, finite). `rowNames` (m, or empty) name the rows in messages. Throws
  /// musco::Error on inconsistent sizes or a column outside [0, numInputs).
  ScaledTrackingResidual(std::string name, int numInputs, std::vector<int> columns,
                         std::vector<int> scaleColumns, Eigen::MatrixXd reference,
                         std::vector<std::string> rowNames = {});

  int numGridPoints() const { return static_cast<int>(reference_.rows()); }
  std::string getOutputName(int i) const override;
  void calc(const PointContext& ctx, const double* z, double* values) const override;
  void calcJacobian(const PointContext& ctx, const double* z, double* jacobian) const override;
  void calcHessian(const PointContext& ctx, const double* z, const double* weights,
                   double* hessian) const override;

 private:
  std::vector<int> columns_, scaleColumns_;
  Eigen::MatrixXd reference_;
  std::vector<std::string> rowNames_;
};

}  // namespace musco

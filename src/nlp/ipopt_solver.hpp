#pragma once
// Solves a transcribed optimal control problem with Ipopt (interior point, exact first and
// second derivatives from the transcription, MUMPS):
//   min_x J(x)  s.t.  g_L ≤ g(x) ≤ g_U,  x_L ≤ x ≤ x_U
// with J, ∇J, g, ∂g/∂x and the lower triangle of σ∇²J + Σ λ_r ∇²g_r from Transcription.
// Ipopt 3.11.9, C++ TNLP API only (libSimTKmath exports Ipopt's C names, platform.md trap 2);
// MUMPS is the only linear solver (trap 4). mumps_mem_percent 10 measured ~25 % faster here
// (platform.md "Cost figures"); the pivot order is chosen by NLP size (IpoptOptions).
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "nlp/solve_result.hpp"
#include "transcription/transcription.hpp"

namespace musco {

struct IpoptOptions {
  double tolerance = 1e-3;            // tol (MocoInverse default)
  double constraintTolerance = 1e-3;  // constr_viol_tol
  int maxIterations = 3000;           // max_iter
  int printLevel = 0;                 // Ipopt's own output, 0..12
  bool progress = true;               // one stderr line per iteration (musco::progress)
  /// mumps_pivot_order; kAutomaticPivotOrder = SCOTCH (3), the fastest on the three benchmark
  /// cases with OpenBLAS (measurements in ipopt_solver.cpp).
  int mumpsPivotOrder = kAutomaticPivotOrder;
  static constexpr int kAutomaticPivotOrder = -1;
  static constexpr int kScotchPivotOrder = 3;
  int mumpsMemPercent = 10;                    // mumps_mem_percent
  std::string hessianApproximation = "exact";  // or "limited-memory"
  /// Anything else, passed through as Ipopt options (never linear_solver: only MUMPS exists).
  std::vector<std::pair<std::string, std::string>> stringOptions;
  std::vector<std::pair<std::string, int>> integerOptions;
  std::vector<std::pair<std::string, double>> numericOptions;
};

/// Starts from `guess` (numVariables entries); throws musco::Error when its size is wrong or an
/// option is rejected. A failed solve is not an exception: see SolveResult::success.
SolveResult solveWithIpopt(const Transcription& transcription, const Eigen::VectorXd& guess,
                           const IpoptOptions& options = {});

}  // namespace musco

#pragma once
// Solves a transcribed optimal control problem with Ipopt (interior point, exact first and
// second derivatives from the transcription, MUMPS):
//   min_x J(x)  s.t.  g_L ≤ g(x) ≤ g_U,  x_L ≤ x ≤ x_U
// with J, ∇J, g, ∂g/∂x and the lower triangle of σ∇²J + Σ λ_r ∇²g_r from Transcription.
// Ipopt 3.11.9, C++ TNLP API only (libSimTKmath exports Ipopt's C names, platform.md trap 2);
// MUMPS is the only linear solver (trap 4). mumps_mem_percent 10 measured ~25 % faster here
// (platform.md "Cost figures"); the pivot order is chosen by NLP size (IpoptOptions).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "nlp/solve_result.hpp"
#include "transcription/transcription.hpp"

namespace musco {

/// One Ipopt iteration as its intermediate callback reports it (the figures of the progress line).
struct IterationInfo {
  int iteration = 0;
  bool restoration = false;        ///< in Ipopt's restoration phase
  double objective = 0;            ///< Ipopt's objective at this iterate
  double primalInfeasibility = 0;  ///< inf_pr (constraint violation)
  double dualInfeasibility = 0;    ///< inf_du
  double barrierParameter = 0;     ///< mu
};

/// Called on the solving thread after every iteration; returning false stops Ipopt at that
/// iterate (SolveStatus::UserStop, the last iterate kept). Used by the Python bindings for
/// progress bars and KeyboardInterrupt.
using IterationCallback = std::function<bool(const IterationInfo&)>;

struct IpoptOptions {
  double tolerance = 1e-3;            // tol (MocoInverse default)
  double constraintTolerance = 1e-3;  // constr_viol_tol
  int maxIterations = 3000;           // max_iter
  int printLevel = 0;                 // Ipopt's own output, 0..12
  bool progress = true;               // one stderr line per iteration (musco::progress)
  /// Wall-clock limit on Ipopt's run, seconds (≤ 0: none). Ipopt's own max_cpu_time counts CPU
  /// time; this is checked in every iteration's intermediate callback, which then stops Ipopt:
  /// status SolveStatus::MaximumTime, "Maximum_WallTime_Exceeded", the last iterate kept.
  double maxWallTime = 0;
  /// Optional; see IterationCallback.
  IterationCallback onIteration;
  /// mumps_pivot_order; kAutomaticPivotOrder = SCOTCH (3), the fastest on the three benchmark
  /// cases with OpenBLAS (measurements in ipopt_solver.cpp).
  int mumpsPivotOrder = kAutomaticPivotOrder;
  static constexpr int kAutomaticPivotOrder = -1;
  static constexpr int kScotchPivotOrder = 3;
  int mumpsMemPercent = 10;                    // mumps_mem_percent
  std::string hessianApproximation = "exact";  // or "limited-memory"
  /// mu_init, the barrier parameter of the first iterations: Ipopt's default here; the muscle
  /// redundancy problems start lower (inverse/inverse_pipeline.cpp, with the measurements).
  double initialBarrier = 0.1;
  /// obj_scaling_factor s; kAutomaticObjectiveScaling chooses s = n_b / |J(x0)| (below).
  double objectiveScaling = kAutomaticObjectiveScaling;
  static constexpr double kAutomaticObjectiveScaling = -1.0;
  /// Anything else, passed through as Ipopt options (never linear_solver: only MUMPS exists).
  std::vector<std::pair<std::string, std::string>> stringOptions;
  std::vector<std::pair<std::string, int>> integerOptions;
  std::vector<std::pair<std::string, double>> numericOptions;
  /// NAME, VALUE pairs as the user typed them (`--ipopt-option NAME=VALUE`), typed by Ipopt's own
  /// option registry and set after everything above, so they override it. An unknown name, a
  /// value of the wrong type or one Ipopt refuses is an InputError naming the option.
  std::vector<std::pair<std::string, std::string>> textOptions;
};

/// "NAME=VALUE" (an `--ipopt-option` or `ipopt-option` entry) split at its first '=' into
/// IpoptOptions::textOptions' pair; false, leaving `out` alone, when there is no '=' or NAME is
/// empty (the caller names where the entry came from).
bool splitIpoptOption(const std::string& entry, std::pair<std::string, std::string>& out);

/// Every `--ipopt-option` entry split into `out` (appended, in order); InputError
/// "--ipopt-option 'ENTRY': expected NAME=VALUE" for the first that is not.
void appendIpoptOptions(const std::vector<std::string>& entries,
                        std::vector<std::pair<std::string, std::string>>& out);

/// Why Ipopt would not take NAME=VALUE (no such option, a value of the wrong type or outside
/// its rule, a linear solver other than MUMPS), or empty when it would: for readers that check
/// an option where it is written (a problem file's line) rather than when the solve starts.
std::string checkIpoptOption(const std::string& name, const std::string& value);

/// The automatic objective scaling. Ipopt stops on the barrier problem of its last μ, which
/// never drops below μ_min = tol / (barrier_tol_factor + 1) = tol / 11. There every variable at a
/// bound sits at x − x_L ≈ μ / z (z its bound multiplier: the cost's slope there), and the
/// objective exceeds the optimum by ≈ n_active·μ in Ipopt's units. Effort costs are small
/// (∫e² dt over a gait cycle ≈ 1, slopes ≈ 1e-4 per variable), so unscaled, at tol = 1e-4,
/// inactive muscles sat ~0.04 above their bound and the rajagopal18 preset stopped 0.8 % above
/// its optimum (gait10dof18musc at tol 1e-3: 2.6 %). With the objective scaled by
///   s = clamp(n_b / (11·|J(x0)|), 1, 1e6),   n_b = variables with a finite bound,
/// the relative excess is ≤ n_active·(tol/11) / (s·J*) ≤ tol·J(x0)/J*, so the tolerance bounds
/// the relative objective error, as in Moco. Measured (relative excess over the 1e-8 optimum,
/// iterations; unscaled → scaled): rajagopal18 preset (tol 1e-4) 8.2e-3, 20 → 6.3e-5, 18 (Moco's
/// own solution 3.7e-5); gait10dof18musc (1e-3) 2.6e-2, 14 → 5.8e-5, 16; rajagopal80 study
/// (1e-3) 2.0e-4, 16 → 3.0e-6, 30 (Moco 4e-6).
double calcAutomaticObjectiveScaling(const Transcription& transcription,
                                     const Eigen::VectorXd& guess);

/// Starts from `guess` (numVariables entries); throws musco::Error when its size is wrong or an
/// option is rejected. A failed solve is not an exception: see SolveResult::success.
SolveResult solveWithIpopt(const Transcription& transcription, const Eigen::VectorXd& guess,
                           const IpoptOptions& options = {});

}  // namespace musco

#include "nlp/ipopt_solver.hpp"

#include <fmt/format.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "common/error.hpp"
#include "nlp/deterministic_ordering.hpp"
#include "nlp/solver_heap.hpp"
#include "nlp/transcription_tnlp.hpp"

namespace musco {

namespace {

std::pair<SolveStatus, const char*> translate(Ipopt::ApplicationReturnStatus status) {
  using S = SolveStatus;
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return {S::Success, "Solve_Succeeded"};
    case Ipopt::Solved_To_Acceptable_Level:
      return {S::AcceptableLevel, "Solved_To_Acceptable_Level"};
    case Ipopt::Infeasible_Problem_Detected:
      return {S::Infeasible, "Infeasible_Problem_Detected"};
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return {S::SearchDirectionTooSmall, "Search_Direction_Becomes_Too_Small"};
    case Ipopt::Diverging_Iterates:
      return {S::Diverging, "Diverging_Iterates"};
    case Ipopt::User_Requested_Stop:
      return {S::UserStop, "User_Requested_Stop"};
    case Ipopt::Feasible_Point_Found:
      return {S::Success, "Feasible_Point_Found"};
    case Ipopt::Maximum_Iterations_Exceeded:
      return {S::MaximumIterations, "Maximum_Iterations_Exceeded"};
    case Ipopt::Restoration_Failed:
      return {S::RestorationFailed, "Restoration_Failed"};
    case Ipopt::Error_In_Step_Computation:
      return {S::NumericalFailure, "Error_In_Step_Computation"};
    case Ipopt::Maximum_CpuTime_Exceeded:
      return {S::MaximumIterations, "Maximum_CpuTime_Exceeded"};
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return {S::InvalidProblem, "Not_Enough_Degrees_Of_Freedom"};
    case Ipopt::Invalid_Problem_Definition:
      return {S::InvalidProblem, "Invalid_Problem_Definition"};
    case Ipopt::Invalid_Option:
      return {S::InvalidProblem, "Invalid_Option"};
    case Ipopt::Invalid_Number_Detected:
      return {S::NumericalFailure, "Invalid_Number_Detected"};
    case Ipopt::Unrecoverable_Exception:
      return {S::InternalError, "Unrecoverable_Exception"};
    case Ipopt::NonIpopt_Exception_Thrown:
      return {S::InternalError, "NonIpopt_Exception_Thrown"};
    case Ipopt::Insufficient_Memory:
      return {S::InternalError, "Insufficient_Memory"};
    case Ipopt::Internal_Error:
      return {S::InternalError, "Internal_Error"};
  }
  return {S::InternalError, "Unknown_Status"};
}

void require(bool accepted, const std::string& name) {
  if (!accepted) throw Error(fmt::format("Ipopt rejected option '{}'", name));
}

/// Sets NAME=VALUE with the type Ipopt registered for NAME; the reason when it cannot be set
/// (empty: set).
std::string applyTextOption(Ipopt::IpoptApplication& app, const std::string& name,
                            const std::string& value) {
  if (name == "linear_solver" && value != "mumps")
    return "only the mumps linear solver is available";
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option = app.RegOptions()->GetOption(name);
  if (!Ipopt::IsValid(option)) return "Ipopt has no option of that name";
  Ipopt::OptionsList& list = *app.Options();
  const char* begin = value.c_str();
  char* end = nullptr;
  bool accepted = false;
  switch (option->Type()) {
    case Ipopt::OT_Number: {
      const double number = std::strtod(begin, &end);
      if (value.empty() || *end != '\0') return "expected a number";
      // Ipopt's bounds are comparisons, which inf passes (tol=1e999 stopped at once) and NaN
      // fails with a message about the bound, not about the value.
      if (!std::isfinite(number)) return "expected a finite number";
      accepted = list.SetNumericValue(name, number);
      break;
    }
    case Ipopt::OT_Integer: {
      const long number = std::strtol(begin, &end, 10);
      if (value.empty() || *end != '\0' || number < std::numeric_limits<Ipopt::Index>::min() ||
          number > std::numeric_limits<Ipopt::Index>::max())
        return "expected an integer";
      accepted = list.SetIntegerValue(name, static_cast<Ipopt::Index>(number));
      break;
    }
    default:
      accepted = list.SetStringValue(name, value);
  }
  return accepted ? "" : "Ipopt refused the value (its rule is printed above)";
}

/// Sets one `--ipopt-option NAME=VALUE`; InputError naming it when it cannot be set.
void setTextOption(Ipopt::IpoptApplication& app, const std::string& name,
                   const std::string& value) {
  const std::string reason = applyTextOption(app, name, value);
  if (!reason.empty())
    throw InputError(fmt::format("--ipopt-option {}={}: {}", name, value, reason));
}

}  // namespace

std::string checkIpoptOption(const std::string& name, const std::string& value) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication();
  app->Options()->SetStringValue("sb", "yes");
  return applyTextOption(*app, name, value);
}

bool splitIpoptOption(const std::string& entry, std::pair<std::string, std::string>& out) {
  const size_t eq = entry.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  out = {entry.substr(0, eq), entry.substr(eq + 1)};
  return true;
}

void appendIpoptOptions(const std::vector<std::string>& entries,
                        std::vector<std::pair<std::string, std::string>>& out) {
  for (const std::string& entry : entries) {
    std::pair<std::string, std::string> option;
    if (!splitIpoptOption(entry, option))
      throw InputError(fmt::format("--ipopt-option '{}': expected NAME=VALUE", entry));
    out.push_back(std::move(option));
  }
}

double calcAutomaticObjectiveScaling(const Transcription& transcription,
                                     const Eigen::VectorXd& guess) {
  const int n = transcription.numVariables();
  std::vector<double> lower(n), upper(n);
  transcription.getVariableBounds(lower.data(), upper.data());
  int bounded = 0;
  for (int i = 0; i < n; ++i)
    if (std::isfinite(lower[i]) || std::isfinite(upper[i])) ++bounded;
  Transcription::Workspace ws = transcription.createWorkspace();
  const double j0 = std::abs(transcription.calcObjective(ws, guess.data()));
  if (!(j0 > 0) || !std::isfinite(j0)) return 1.0;
  return std::clamp(bounded / (11.0 * j0), 1.0, 1e6);
}

SolveResult solveWithIpopt(const Transcription& transcription, const Eigen::VectorXd& guess,
                           const IpoptOptions& options) {
  if (guess.size() != transcription.numVariables())
    throw Error(fmt::format("Ipopt: initial guess has {} entries, the NLP has {} variables",
                            guess.size(), transcription.numVariables()));
  // Page faults were a fifth of a rajagopal80 run (solver_heap.hpp). Interleaved medians of 5,
  // end to end: rajagopal80 0.92 -> 0.79 s (17 000 -> 1 900 faults, peak RSS 66 -> 72 MB),
  // rajagopal18 0.24 -> 0.20 s, gait10dof18musc 0.54 -> 0.45 s; iterates unchanged (same
  // iterations and objectives).
  prepareSolverHeap();
  // Constructed directly, not through IpoptApplicationFactory (a C name libSimTKmath exports).
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = new Ipopt::IpoptApplication();
  Ipopt::SmartPtr<Ipopt::OptionsList> o = app->Options();
  o->SetStringValue("sb", "yes");  // no banner; absent in some builds, so not required
  require(o->SetNumericValue("tol", options.tolerance), "tol");
  require(o->SetNumericValue("constr_viol_tol", options.constraintTolerance), "constr_viol_tol");
  // Moco's settings: the dual and complementarity tests at the same tolerance, unscaled.
  // (Measured: no effect on the three benchmark cases; kept so the tests mean what Moco's do.)
  require(o->SetNumericValue("dual_inf_tol", options.tolerance), "dual_inf_tol");
  require(o->SetNumericValue("compl_inf_tol", options.tolerance), "compl_inf_tol");
  const double objectiveScaling =
      options.objectiveScaling == IpoptOptions::kAutomaticObjectiveScaling
          ? calcAutomaticObjectiveScaling(transcription, guess)
          : options.objectiveScaling;
  require(o->SetNumericValue("obj_scaling_factor", objectiveScaling), "obj_scaling_factor");
  require(o->SetIntegerValue("max_iter", options.maxIterations), "max_iter");
  require(o->SetNumericValue("mu_init", options.initialBarrier), "mu_init");
  require(o->SetIntegerValue("print_level", options.printLevel), "print_level");
  // MUMPS fill-reducing order, measured on the benchmark cases (tools/bench/inverse_bench.py,
  // wall time end to end, medians of 5, three interleaved batches, 2-core machine at load ~1,
  // OpenBLAS as tools/install-deps.sh installs it):
  //   case (NLP variables)      0 AMD     3 SCOTCH   5 METIS
  //   rajagopal18 (3195)        0.29 s    0.27 s     0.32 s
  //   gait10dof18musc (10250)   0.67 s    0.62 s     0.63–0.65 s
  //   rajagopal80 (18018)       1.76 s    1.13 s     1.14–1.42 s   (two batches of 3)
  // Iterations and objectives are identical for every order (20, 20, 16). Debian's sequential
  // MUMPS is built without METIS: order 5 falls back to MUMPS's automatic choice (INFOG(7): AMF
  // on rajagopal18, SCOTCH on rajagopal80), so the METIS column above is that fallback.
  // Re-measured with the settings below (no MC64, no scaling, heap prepared), medians of 5:
  // rajagopal18 SCOTCH 0.185 s, AMD 0.276, AMF 0.283, QAMD 0.274; gait10dof18musc SCOTCH 0.40 s,
  // AMD 0.62, AMF 0.63, QAMD 0.62. SCOTCH's analysis is 45–220 ms of the run (MUMPS job 1 with a
  // given SCOTCH permutation takes 23 ms on rajagopal80), but its elimination tree factors
  // 1.5–2× faster than the AMD family's. With the reference BLAS (session 1, callgrind and CPU
  // time) AMD was best below ~6000 variables and "METIS" (the fallback) above, SCOTCH close to
  // both; AMF, PORD and QAMD were slower on rajagopal80.
  const int pivotOrder = options.mumpsPivotOrder != IpoptOptions::kAutomaticPivotOrder
                             ? options.mumpsPivotOrder
                             : IpoptOptions::kScotchPivotOrder;
  require(o->SetIntegerValue("mumps_pivot_order", pivotOrder), "mumps_pivot_order");
  // No MC64 permutation/scaling (default 7, automatic): with OpenBLAS and SCOTCH it costs a
  // fifth of the run. Same conditions, two interleaved batches of 3: rajagopal18 0.23–0.29 s
  // (0.27–0.28 with it), gait10dof18musc 0.51 s (0.61–0.71), rajagopal80 0.90–0.92 s
  // (1.11–1.17); iterations, objectives and residuals identical. (With the reference BLAS and
  // AMD it cost instructions on rajagopal18: session 1.)
  require(o->SetIntegerValue("mumps_permuting_scaling", 0), "mumps_permuting_scaling");
  require(o->SetIntegerValue("mumps_mem_percent", options.mumpsMemPercent), "mumps_mem_percent");
  // Three settings that leave every benchmark case at the same iterations and objective (10
  // digits) and the force-balance residual below 1e-11 N·m (was 7e-14), measured with the heap
  // prepared (solver_heap.hpp), interleaved medians of 5 (base -> with the setting alone):
  //   case               base     refinement 0   multiplier init 0   MUMPS scaling 0
  //   rajagopal80        1.04 s   0.91 s         0.92 s              0.90 s
  //   rajagopal18        0.26 s   0.25 s         0.25 s              0.25 s
  //   gait10dof18musc    0.56 s   0.56 s         0.56 s              0.61 s (noise: 0.50–0.89)
  // and all three together, a second batch at load ~2: rajagopal80 1.29 -> 1.09 s, rajagopal18
  // 0.38 -> 0.34 s, gait10dof18musc 0.81 -> 0.69 s.
  // - min_refinement_steps 0: one back-solve per search direction instead of two; Ipopt still
  //   refines when the residual ratio exceeds residual_ratio_max (1e-10).
  // - constr_mult_init_max 0: y0 = 0 instead of the least-squares estimate, which cost one more
  //   factorization of a different matrix (19 -> 18 factorizations on rajagopal80).
  // - mumps_scaling 0: MUMPS's automatic scaling (77) spent ~5 % of each factorization on
  //   simultaneous row/column scaling; the KKT systems here factor as accurately without it.
  // Tried and not kept: nlp_scaling_method none (rajagopal18 20 -> 32 iterations, gait 20 ->
  // 22); mu_init 1e-2 (rajagopal80 16 -> 14 iterations but gait's objective 13.917 -> 13.968,
  // beyond the tolerance); mu_strategy adaptive (rajagopal80 13 iterations at 40 back-solves,
  // no faster; rajagopal18 objective 0.8447 -> 0.8379, 24 iterations; gait 23 iterations);
  // mu_oracle probing (rajagopal80 36 iterations); mehrotra_algorithm (61); bound_push and
  // bound_frac 1e-4 (identical iterates: the guess is interior already).
  require(o->SetIntegerValue("min_refinement_steps", 0), "min_refinement_steps");
  require(o->SetNumericValue("constr_mult_init_max", 0.0), "constr_mult_init_max");
  require(o->SetIntegerValue("mumps_scaling", 0), "mumps_scaling");
  // An inertia correction starts at δ_w = 1e-2 instead of 1e-4: on rajagopal80 and rajagopal18
  // the 1e-4 attempt always failed and cost one factorization more (18 -> 17, 29 -> 28), and
  // every accepted δ_w was the same, so iterations and objectives are identical on the three
  // cases. Interleaved medians of 5: rajagopal80 0.79 -> 0.76 s, rajagopal18 0.188 -> 0.179 s,
  // gait10dof18musc 0.38 -> 0.39 s (same 20 factorizations: noise). 1e-3 was worse (rajagopal80
  // 19 iterations, objective 2906.016).
  require(o->SetNumericValue("first_hessian_perturbation", 1e-2), "first_hessian_perturbation");
  require(o->SetStringValue("hessian_approximation", options.hessianApproximation),
          "hessian_approximation");
  for (const auto& [name, value] : options.stringOptions) {
    if (name == "linear_solver" && value != "mumps")
      throw Error(fmt::format("Ipopt: linear_solver '{}' is not available, only mumps", value));
    require(o->SetStringValue(name, value), name);
  }
  for (const auto& [name, value] : options.integerOptions)
    require(o->SetIntegerValue(name, value), name);
  for (const auto& [name, value] : options.numericOptions)
    require(o->SetNumericValue(name, value), name);
  for (const auto& [name, value] : options.textOptions) setTextOption(*app, name, value);

  SolveResult result;
  result.x = guess;
  result.objectiveScaling = objectiveScaling;
  // "": never read an ipopt.opt from the working directory, which would silently override
  // these settings.
  const Ipopt::ApplicationReturnStatus init = app->Initialize(std::string());
  if (init != Ipopt::Solve_Succeeded)
    throw Error(fmt::format("Ipopt failed to initialise ({})", translate(init).second));

  Ipopt::SmartPtr<internal::TranscriptionTnlp> tnlp =
      new internal::TranscriptionTnlp(transcription, guess, options.progress, result);
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = Ipopt::GetRawPtr(tnlp);
  tnlp->setIterationCallback(&options.onIteration);
  const auto start = std::chrono::steady_clock::now();
  if (options.maxWallTime > 0)
    tnlp->setDeadline(start +
                      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(std::min(options.maxWallTime, 1e9))));
  makeOrderingDeterministic();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.solveTime =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const auto [code, text] = translate(status);
  result.status = code;
  result.statusText = text;
  if (status == Ipopt::User_Requested_Stop && tnlp->deadlinePassed()) {
    result.status = SolveStatus::MaximumTime;
    result.statusText = "Maximum_WallTime_Exceeded";
  }
  result.success = code == SolveStatus::Success || code == SolveStatus::AcceptableLevel;
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();

  const auto& costs = transcription.getProblem().getCosts();
  std::vector<double> terms(costs.size());
  Transcription::Workspace ws = transcription.createWorkspace();
  // Ipopt projects its last iterate onto the original bounds (honor_original_bounds), so the
  // objective is re-evaluated where the returned x is.
  result.objective = transcription.calcObjective(ws, result.x.data());
  transcription.calcObjectiveTerms(ws, result.x.data(), terms.data());
  for (size_t c = 0; c < costs.size(); ++c)
    result.objectiveTerms.emplace_back(costs[c].integrand->getName(), terms[c]);
  return result;
}

}  // namespace musco

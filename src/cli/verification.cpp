#include "cli/verification.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "cli/command_registry.hpp"
#include "common/log.hpp"
#include "inverse/inverse_pipeline.hpp"
#include "io/atomic_file.hpp"
#include "verify/forward_simulation.hpp"
#include "verify/inverse_forward_problem.hpp"
#include "verify/verify_plots.hpp"
#include "verify/verify_report.hpp"

namespace musco::cli {
namespace {

/// "KP,KD" → (KP, KD), both finite and ≥ 0; false otherwise.
bool parseGains(const std::string& text, double& kp, double& kd) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos) return false;
  const std::string a = text.substr(0, comma), b = text.substr(comma + 1);
  char* end = nullptr;
  kp = std::strtod(a.c_str(), &end);
  if (a.empty() || *end != '\0') return false;
  kd = std::strtod(b.c_str(), &end);
  if (b.empty() || *end != '\0') return false;
  return std::isfinite(kp) && std::isfinite(kd) && kp >= 0 && kd >= 0;
}

}  // namespace

ForwardOptions makeForwardOptions(const ForwardCliOptions& forward) {
  ForwardOptions options;
  if (!forward.trackGains.empty()) {
    options.track = true;
    parseGains(forward.trackGains, options.trackKp, options.trackKd);
  }
  return options;
}

void addForwardOptions(CLI::App* cmd, ForwardCliOptions& o, CLI::Option* needs) {
  CLI::Option* flag =
      cmd->add_flag("--forward", o.forward,
                    "Also simulate the full multibody forward dynamics driven by the solution's "
                    "controls (CVODES) and add each coordinate's drift to the verification report");
  CLI::Option* gains =
      cmd->add_option("--track-gains", o.trackGains,
                      "KP,KD: add PD tracking forces KP·(q_ref − q) + KD·(u_ref − u) on every "
                      "balanced coordinate (N·m/rad, N·m·s/rad; N/m, N·s/m) and report them "
                      "(implies --forward)")
          ->check([](const std::string& text) {
            double kp, kd;
            return parseGains(text, kp, kd)
                       ? std::string()
                       : "expected two non-negative numbers KP,KD (e.g. 1000,100), got '" + text +
                             "'";
          });
  if (needs != nullptr) {
    flag->needs(needs);
    gains->needs(needs);
  }
}

void addPlotsOption(CLI::App* cmd, std::string& plotsDir, CLI::Option* needs) {
  CLI::Option* option = cmd->add_option(
      "--plots", plotsDir,
      "Folder (created if missing) for SVG figures: activation_<muscle>.svg and "
      "tendon_force_<muscle>.svg (solution vs CVODES and IDAS replays), and drift.svg with "
      "--forward");
  if (needs != nullptr) option->needs(needs);
}

int runVerification(const InverseCase& c, const Eigen::MatrixXd& trajectory,
                    const std::string& jsonPath, const ForwardCliOptions& forward,
                    const std::string& plotsDir) {
  if (!plotsDir.empty()) createPlotDirectory(plotsDir);
  progress("verifying: CVODES and IDAS replay of {} muscles", c.problem->getMuscles().size());
  const VerifyReport report = verifySolution(*c.problem, trajectory, c.transcriptionOptions);
  std::string json = toJson(report);
  std::string forwardSummary;
  bool forwardFailed = false;
  std::string forwardFailure;
  std::optional<ForwardReport> forwardReport;
  if (forward.forward || !forward.trackGains.empty()) {
    const ForwardOptions options = makeForwardOptions(forward);
    progress("verifying: forward simulation of the multibody system{}",
             options.track
                 ? fmt::format(" with tracking gains KP {} KD {}", options.trackKp, options.trackKd)
                 : std::string(" (open loop)"));
    const ForwardReport fr = simulateForward(makeInverseForwardProblem(c, trajectory), options);
    json = addForwardJson(json, fr);
    forwardSummary = formatSummary(fr);
    forwardFailed = !fr.succeeded();
    forwardFailure = fr.failure;
    forwardReport = fr;
  }
  writeFileAtomically(jsonPath, json + "\n");
  size_t plotCount = 0;
  if (!plotsDir.empty()) {
    progress("verifying: writing SVG plots to {}", plotsDir);
    plotCount =
        writeVerifyPlots(plotsDir, report, forwardReport ? &*forwardReport : nullptr).size();
  }
  fmt::print("{}", formatSummary(report));
  fmt::print("{}", forwardSummary);
  if (forwardFailed)
    fmt::print(stderr, "warning: the forward simulation did not reach the end: {}\n",
               forwardFailure);
  fmt::print("verification: {} (report: {})\n", report.pass ? "pass" : "FAIL", jsonPath);
  if (!plotsDir.empty()) fmt::print("plots: {} SVG files in {}\n", plotCount, plotsDir);
  if (report.pass) return kSuccess;
  for (const std::string& failure : report.failures) fmt::print(stderr, "error: {}\n", failure);
  return kFailed;
}

}  // namespace musco::cli

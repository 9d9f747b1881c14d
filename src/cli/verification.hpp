#pragma once
// Verification of an inverse solution by forward integration (verify/), as `musco verify` and
// `musco inverse --verify` run it: replay, summary on stdout, JSON report written atomically.
// With --forward, the full multibody forward simulation (verify/forward_simulation.hpp) adds a
// "forward" section to the report and a per-coordinate drift summary; it never changes the
// verdict (drift is reported, not judged), but an integration failure is printed. With --plots
// DIR, the figures of verify/verify_plots.hpp (SVG) are written into DIR as well.
#include <Eigen/Core>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace musco {
struct InverseCase;
struct ForwardOptions;
}  // namespace musco

namespace musco::cli {

struct ForwardCliOptions {
  bool forward = false;
  std::string trackGains;  ///< "KP,KD" (implies forward)
};

/// The simulation options these ask for (tracking with the gains of --track-gains).
ForwardOptions makeForwardOptions(const ForwardCliOptions& options);

/// --forward and --track-gains KP,KD on `cmd`; with `needs`, both require that option.
void addForwardOptions(CLI::App* cmd, ForwardCliOptions& options, CLI::Option* needs = nullptr);

/// --plots DIR on `cmd`; with `needs`, it requires that option.
void addPlotsOption(CLI::App* cmd, std::string& plotsDir, CLI::Option* needs = nullptr);

/// Returns kSuccess when the verdict passes, kFailed (with the failures on stderr) otherwise.
/// A non-empty `plotsDir` is created before anything is computed (InputError when it cannot
/// be) and receives the SVG figures.
int runVerification(const InverseCase& inverseCase, const Eigen::MatrixXd& trajectory,
                    const std::string& jsonPath, const ForwardCliOptions& forward = {},
                    const std::string& plotsDir = {});

}  // namespace musco::cli

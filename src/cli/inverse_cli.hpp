#pragma once
// The options that describe an inverse problem (model, data, window, muscles, reserves,
// transcription, tolerances), shared by `musco inverse` and `musco verify` so both rebuild the
// same problem from the same command line or setup file.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "inverse/inverse_options.hpp"

namespace musco::cli {

struct InverseProblemOptions {
  InverseOptions inverse;
  std::string transcription = "hermite-simpson", tendon = "model";
  std::vector<std::string> weld;
  std::optional<double> maxTime;  ///< --max-time (s), into inverse.maxTime
  std::string emgMode = "track";
  std::vector<double> emgScaleBounds{0.01, 1.0};
};

/// Adds --model, --kinematics, … --initial-guess to `cmd`, storing into `o`. A command that
/// reads the problem but solves nothing (`musco verify`) passes a `solverGroup` heading: the
/// solver's options (tolerances, limits, scaling, --ipopt-option, --initial-guess) are listed
/// under it in --help, still accepted so the inverse's setup file can be reused.
void addInverseProblemOptions(CLI::App* cmd, InverseProblemOptions& o,
                              const std::string& solverGroup = "");

/// Converts the text options into `o.inverse` (InputError naming the option when invalid).
void resolveInverseProblemOptions(InverseProblemOptions& o);

}  // namespace musco::cli

// `musco calibrate MANIFEST.toml`: muscle parameters estimated from several trials of one
// subject in one NLP (docs/calibrate.md). Thin: manifest → run (calibration_run.hpp) →
// calibrated model, estimates table and per-trial solutions, written only on success (the
// solutions always, for a failed solve's diagnosis).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "cli/calibration_manifest.hpp"
#include "cli/calibration_run.hpp"
#include "cli/command_registry.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/atomic_file.hpp"
#include "io/table_writer.hpp"

namespace musco::cli {
namespace {

namespace fs = std::filesystem;

struct CalibrateOptions {
  std::string manifest, outputModel, estimates, solutions;
  bool quiet = false;
};

int runCalibrate(CalibrateOptions& o) {
  setQuiet(o.quiet);
  CalibrationManifest manifest = readCalibrationManifest(o.manifest);
  const std::string model = manifest.trials.front().inverse.model;
  if (o.estimates.empty())
    o.estimates = (fs::path(o.outputModel).parent_path() /
                   (fs::path(o.outputModel).stem().string() + "_estimates.tsv"))
                      .string();
  checkOutputPath(o.outputModel);
  checkOutputPath(o.estimates);
  std::error_code same;
  if (fs::exists(o.outputModel) && fs::equivalent(o.outputModel, model, same))
    throw InputError("--output-model: '" + o.outputModel +
                     "' is the input model; write the calibrated model to another file");
  if (!o.solutions.empty() && !fs::is_directory(o.solutions))
    throw InputError("--solutions: '" + o.solutions + "' is not a folder");

  const CalibrationRun run = runCalibration(std::move(manifest), !o.quiet);
  fmt::print("{}", run.summary);
  if (!o.solutions.empty())
    for (size_t i = 0; i < run.trialSolutions.size(); ++i) {
      const std::string path = (fs::path(o.solutions) / (run.trialNames[i] + ".sto")).string();
      writeTable(path, run.trialSolutions[i]);
      fmt::print("solution: {}\n", path);
    }
  if (!run.success) {
    std::fprintf(stderr, "error: %s\nno calibrated model or estimates were written\n",
                 run.failure.c_str());
    return kFailed;
  }
  writeFileAtomically(o.outputModel, run.calibratedModel);
  writeFileAtomically(o.estimates, run.estimates);
  fmt::print("calibrated model: {}\nestimates: {}\n", o.outputModel, o.estimates);
  return kSuccess;
}

void addCalibrateCommand(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Estimate muscle parameters (optimal fiber length, tendon slack length, tendon "
      "stiffness) from several trials of one subject in one problem (docs/calibrate.md)");
  cmd->add_option("manifest", o->manifest, "The calibration manifest (TOML: trials, [calibrate])")
      ->required();
  cmd->add_option("--output-model", o->outputModel,
                  "The calibrated .osim: the input model with only the estimated properties "
                  "changed")
      ->required();
  cmd->add_option("--estimates", o->estimates,
                  "Table of the estimates (TSV; default: <output-model stem>_estimates.tsv)");
  cmd->add_option("--solutions", o->solutions,
                  "Folder for each trial's solution (<trial>.sto, musco inverse's layout)");
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { setExitCode(runCalibrate(*o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(44, addCalibrateCommand);

}  // namespace musco::cli

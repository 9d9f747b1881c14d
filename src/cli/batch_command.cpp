// `musco batch MANIFEST.toml [--jobs N] [--shard I/N | --slurm [--shards N] [-- sbatch options]
// | --collect]`: many musco runs from one manifest (docs/batch.md, batch/manifest.hpp), each a
// child process of this executable. Thin: the manifest's jobs become command lines here (the
// command line knows each command's options and which of them are paths); batch/ runs them.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "batch/child_process.hpp"
#include "batch/job.hpp"
#include "batch/manifest.hpp"
#include "batch/scheduler.hpp"
#include "batch/shard_summaries.hpp"
#include "batch/shards.hpp"
#include "batch/slurm_submission.hpp"
#include "cli/command_registry.hpp"
#include "cli/did_you_mean.hpp"
#include "cli/setup_file.hpp"
#include "cli/setup_writer.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace musco::cli {
namespace {

namespace fs = std::filesystem;
using namespace musco::batch;

struct BatchOptions {
  std::string manifest, shard, results;
  int jobs = 0;
  int shards = 0;
  bool slurm = false, collect = false, quiet = false, dryRun = false;
  std::vector<std::string> sbatchOptions;
};

CLI::App* findSubcommand(CLI::App& app, const std::string& name) {
  for (CLI::App* c : app.get_subcommands({}))
    if (c->get_name() == name) return c;
  return nullptr;
}

/// "--key=value" → (key, value).
std::pair<std::string, std::string> splitArgument(const std::string& a) {
  const size_t eq = a.find('=');
  return {a.substr(2, eq - 2), eq == std::string::npos ? "true" : a.substr(eq + 1)};
}

/// The job's command line: the setup file's options, then [defaults.<command>], then the job's
/// own keys (later ones win); outputs become names inside the job's folder.
Job makeJob(CLI::App& app, const Manifest& m, const ManifestJob& mj) {
  CLI::App* command = mj.command == "batch" ? nullptr : findSubcommand(app, mj.command);
  if (command == nullptr) {
    std::vector<std::string> names;
    for (CLI::App* c : app.get_subcommands({}))
      if (c->get_name() != "batch") names.push_back(c->get_name());
    const auto near = closestName(mj.command, names);
    throw InputError(m.file, mj.line,
                     "job '" + mj.name + "': unknown command '" + mj.command + "'" +
                         (near ? " (did you mean '" + *near + "'?)" : " (see `musco --help`)"));
  }
  const SetupKeys keys{mj.command, setupKeysOf(*command)};
  Job job;
  job.name = mj.name;
  job.command = mj.command;
  job.dependencies = mj.dependencies;
  job.runAfterFailure = mj.runAfterFailure;

  std::vector<std::pair<std::string, std::string>> options;
  const auto set = [&](const std::string& key, const std::string& value) {
    for (auto& [k, v] : options)
      if (k == key) {
        v = value;
        return;
      }
    options.emplace_back(key, value);
  };
  if (!mj.setup.empty()) {
    if (fs::path(mj.setup).extension() != ".toml")
      throw InputError(
          m.file, mj.setupLine,
          "job '" + mj.name + "': setup file '" + mj.setup + "': expected a .toml file");
    if (!fs::is_regular_file(mj.setup))
      throw InputError(m.file, mj.setupLine,
                       "job '" + mj.name + "': setup file '" + mj.setup + "' not found");
    if (mj.command == "solve") {
      job.inputs.push_back(mj.setup);  // its problem file, read by the command itself
    } else {
      for (const std::string& a : expandSetupFile({mj.setup}, &keys)) {
        const auto [key, value] = splitArgument(a);
        set(key, value);
      }
    }
  } else if (mj.command == "solve") {
    throw InputError(m.file, mj.line,
                     "job '" + mj.name + "': a solve job needs `setup`, its problem file");
  }
  for (const ManifestOption& o : mj.options) {
    if (std::find(keys.names.begin(), keys.names.end(), o.key) == keys.names.end()) {
      const auto near = closestName(o.key, keys.names);
      throw InputError(
          m.file, o.line,
          "job '" + mj.name + "': unknown key '" + o.key + "' for musco " + mj.command +
              (near ? " (did you mean '" + *near + "'?)"
                    : " (`musco " + mj.command + " --write-setup F.toml` lists every key)"));
    }
    // Relative paths are relative to the manifest; a job runs in its own folder, so every
    // input is made absolute: path options, and any other value naming a file beside the
    // manifest (track's `initial-guess = "guess.sto"`).
    std::string value = o.value;
    const fs::path beside = fs::path(m.folder) / value;
    if (referencedJob(value).empty() && !value.empty() && fs::path(value).is_relative() &&
        (isPathKey(o.key) || fs::is_regular_file(beside)))
      value = beside.lexically_normal().string();
    set(o.key, value);
  }

  const std::vector<OutputOption>& outputs = outputOptionsOf(mj.command);
  for (const OutputOption& out : outputs)
    if (out.always && std::none_of(options.begin(), options.end(),
                                   [&](const auto& o) { return o.first == out.key; }))
      options.emplace_back(out.key, out.defaultName);
  for (const auto& [key, value] : options) {
    JobArgument a{key, value, ArgumentKind::Value};
    const bool isOutput = std::any_of(outputs.begin(), outputs.end(),
                                      [&](const OutputOption& o) { return o.key == key; });
    if (isOutput) {
      if (value.empty()) continue;  // not asked for
      a.kind = ArgumentKind::Output;
      a.value = fs::path(value).filename().string();  // always inside the job's folder
      if (a.value.empty() || a.value == "." || a.value == "..")
        throw InputError(m.file, mj.line,
                         "job '" + mj.name + "': output '" + key + "' needs a file name");
    } else if (isPathKey(key) || !referencedJob(value).empty()) {
      a.kind = ArgumentKind::InputPath;
    }
    job.arguments.push_back(a);
  }
  return job;
}

std::pair<int, int> parseShard(const std::string& text) {
  int index = 0, count = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &index, &slash, &count, &extra) != 3 || slash != '/' ||
      count < 1 || index < 1 || index > count)
    throw InputError("--shard " + text + ": expected I/N with 1 ≤ I ≤ N (e.g. --shard 2/8)");
  return {index, count};
}

void printRecords(const std::vector<JobRecord>& records) {
  size_t width = 3;
  for (const JobRecord& r : records) width = std::max(width, r.name.size());
  for (const JobRecord& r : records) {
    std::string figures;
    if (r.objective) figures += fmt::format("  objective {:.6g}", *r.objective);
    if (r.iterations) figures += fmt::format("  {} iterations", *r.iterations);
    if (!r.verify.empty()) figures += "  verify " + r.verify;
    if (r.status == "done" || r.status == "failed")
      figures += fmt::format("  {:.1f} s", r.wallSeconds);
    if (!r.message.empty()) figures += "  " + r.message;
    fmt::print("  {:<11} {:<{}}{}\n", r.status, r.name, width, figures);
  }
}

int exitCodeOf(const std::vector<JobRecord>& records) {
  return std::all_of(records.begin(), records.end(), succeeded) ? kSuccess : kFailed;
}

int runBatch(CLI::App& app, const BatchOptions& o) {
  if (static_cast<int>(o.slurm) + static_cast<int>(o.collect) + static_cast<int>(!o.shard.empty()) >
      1)
    throw InputError("--slurm, --collect and --shard are different ways to run: give one of them");
  if (!o.sbatchOptions.empty() && !o.slurm)
    throw InputError("options after `--` are for sbatch: they need --slurm");
  if (o.shards != 0 && !o.slurm)
    throw InputError("--shards is the number of array tasks of --slurm");
  std::pair<int, int> shard{0, 0};
  if (!o.shard.empty()) shard = parseShard(o.shard);

  const Manifest m = readManifest(o.manifest);
  std::vector<Job> jobs;
  for (const ManifestJob& mj : m.jobs) jobs.push_back(makeJob(app, m, mj));
  std::error_code ec;
  const std::string results =
      fs::absolute(o.results.empty() ? m.results : o.results, ec).lexically_normal().string();

  if (o.dryRun) {
    const std::vector<int> selected =
        shard.second > 0 ? shardJobs(jobs, shard.first, shard.second) : std::vector<int>{};
    for (size_t j = 0; j < jobs.size(); ++j) {
      if (shard.second > 0 && std::find(selected.begin(), selected.end(), j) == selected.end())
        continue;
      Job shown = jobs[j];  // references shown as paths in their jobs' folders
      for (JobArgument& a : shown.arguments)
        if (const std::string name = referencedJob(a.value); !name.empty())
          a.value = resolveReference(a.value, (fs::path(results) / name).string());
      std::string line = "musco";
      for (const std::string& a : commandLine(shown, (fs::path(results) / jobs[j].name).string()))
        line += " " + a;
      std::string after;
      for (int d : jobs[j].dependencies) after += (after.empty() ? "" : ", ") + jobs[d].name;
      fmt::print("{}{}:\n  {}\n", jobs[j].name, after.empty() ? "" : " (after " + after + ")",
                 line);
    }
    return kSuccess;
  }

  if (o.collect) {
    std::vector<int> absent;
    const std::vector<JobRecord> records = collectShardSummaries(results, jobs, absent);
    const std::string path = summaryPath(results);
    writeFileAtomically(path, formatSummaryCsv(records));
    fmt::print("musco batch: {} jobs collected from the shard summaries of {}\n", records.size(),
               results);
    printRecords(records);
    if (!absent.empty()) {
      std::string list;
      for (int i : absent) list += (list.empty() ? "" : ", ") + std::to_string(i);
      fmt::print(stderr, "error: no summary from shard(s) {} (still running, or failed to start)\n",
                 list);
    }
    fmt::print("summary: {}\n", path);
    return absent.empty() ? exitCodeOf(records) : kFailed;
  }

  if (o.slurm) {
    SlurmSubmission s;
    s.executable = currentExecutable();
    s.manifest = fs::absolute(o.manifest, ec).lexically_normal().string();
    s.results = results;
    s.resultsGiven = !o.results.empty();
    const int groups = static_cast<int>(dependencyGroups(jobs).size());
    s.shards = o.shards > 0 ? std::min(o.shards, groups) : groups;
    s.sbatchOptions = o.sbatchOptions;
    fs::create_directories(results, ec);
    const std::string id = submitToSlurm(s, MUSCO_VERSION);
    fmt::print("musco batch: {} jobs in {} array tasks, Slurm job {}\n", jobs.size(), s.shards, id);
    fmt::print("script:  {}\n", (fs::path(results) / "slurm" / "musco-batch.sbatch").string());
    fmt::print("logs:    {}\n", (fs::path(results) / "slurm").string());
    fmt::print("when it has finished: musco batch {} --collect\n", o.manifest);
    return kSuccess;
  }

  std::vector<int> selected;
  if (shard.second > 0) {
    selected = shardJobs(jobs, shard.first, shard.second);
  } else {
    for (size_t j = 0; j < jobs.size(); ++j) selected.push_back(static_cast<int>(j));
  }
  BatchRun run;
  run.results = results;
  run.executable = currentExecutable();
  run.version = MUSCO_VERSION;
  run.concurrency = o.jobs > 0 ? o.jobs : m.concurrency;
  run.progress = !o.quiet;
  const std::vector<JobRecord> records = runJobs(jobs, selected, run);
  const std::string path = summaryPath(results, shard.first, shard.second);
  writeFileAtomically(path, formatSummaryCsv(records));
  fmt::print("musco batch: {} jobs{}, {} at once\n", records.size(),
             shard.second ? fmt::format(" (shard {} of {})", shard.first, shard.second) : "",
             run.concurrency);
  printRecords(records);
  fmt::print("summary: {}\n", path);
  return exitCodeOf(records);
}

void addBatchCommand(CLI::App& app) {
  auto o = std::make_shared<BatchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Many runs from one manifest (docs/batch.md): each job a musco command in its own process, "
      "resumable (finished jobs whose inputs hash the same are skipped), a summary.csv; "
      "--shard and --slurm for a cluster");
  cmd->add_option("manifest", o->manifest, "Batch manifest (.toml)")->required();
  cmd->add_option("--results", o->results,
                  "Results folder (default: the manifest's `results`, else results/ beside it)");
  cmd->add_option("--jobs", o->jobs, "Jobs run at once (default: the manifest's `jobs`, else 1)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", o->shard,
                  "I/N: run only the I-th of N interleaved shards (jobs joined by dependencies "
                  "stay together), writing summary-shard-I-of-N.csv");
  cmd->add_flag("--slurm", o->slurm,
                "Submit the manifest as a Slurm job array, one task per shard (sbatch options "
                "after `--`), then collect with --collect");
  cmd->add_option("--shards", o->shards,
                  "With --slurm: the number of array tasks (default: one per group of dependent "
                  "jobs)")
      ->check(CLI::Range(1, 100000));
  cmd->add_flag("--collect", o->collect,
                "Merge the shard summaries into summary.csv (after --slurm or --shard runs)");
  cmd->add_flag("--dry-run", o->dryRun,
                "Check the manifest and print every job's command line (with --shard: that "
                "shard's); run nothing");
  cmd->add_flag("--quiet", o->quiet, "No progress line");
  cmd->add_option("sbatch-options", o->sbatchOptions, "After `--`: options for sbatch (--slurm)");
  CLI::App* root = &app;
  cmd->callback([o, root] { setExitCode(runBatch(*root, *o)); });
}

}  // namespace

MUSCO_REGISTER_COMMAND(95, addBatchCommand);

}  // namespace musco::cli

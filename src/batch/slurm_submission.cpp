#include "batch/slurm_submission.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "batch/child_process.hpp"
#include "batch/shard_summaries.hpp"
#include "common/error.hpp"
#include "common/log.hpp"
#include "io/atomic_file.hpp"

namespace musco::batch {
namespace {

namespace fs = std::filesystem;

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurpTrimmed(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

std::string formatSbatchScript(const SlurmSubmission& s, const std::string& version) {
  return fmt::format(
      "#!/bin/sh\n"
      "# Written by `musco batch --slurm` (musco {}): one array task per shard of\n"
      "# {}\n"
      "# Task I of {} runs shard I; `musco batch MANIFEST --collect` merges their summaries.\n"
      "exec {} batch {}{} --shard \"$SLURM_ARRAY_TASK_ID/{}\" --jobs "
      "\"${{SLURM_CPUS_PER_TASK:-1}}\"\n",
      version, s.manifest, s.shards, shellQuote(s.executable), shellQuote(s.manifest),
      s.resultsGiven ? " --results " + shellQuote(s.results) : "", s.shards);
}

std::vector<std::string> sbatchArguments(const SlurmSubmission& s, const std::string& script) {
  std::vector<std::string> args = {
      "--parsable", fmt::format("--array=1-{}", s.shards), "--job-name=musco-batch",
      "--output=" + (fs::path(s.results) / "slurm" / "%A_%a.log").string()};
  args.insert(args.end(), s.sbatchOptions.begin(), s.sbatchOptions.end());
  args.push_back(script);
  return args;
}

std::string submitToSlurm(const SlurmSubmission& s, const std::string& version) {
  const fs::path folder = fs::path(s.results) / "slurm";
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw Error("cannot create '" + folder.string() + "': " + ec.message());
  const std::string script = (folder / "musco-batch.sbatch").string();
  writeFileAtomically(script, formatSbatchScript(s, version));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
  // The summaries of an earlier sharding would mix with this one's in --collect.
  for (const ShardSummaryFile& f : findShardSummaries(s.results)) fs::remove(f.path, ec);

  const fs::path out = folder / "sbatch.out", err = folder / "sbatch.err";
  const pid_t pid = startChild(s.sbatch, sbatchArguments(s, script), out.string(), err.string());
  std::optional<ChildExit> e;
  do {
    e = waitForChild(pid);
  } while (!e && errno == EINTR);
  const std::string stdoutText = slurpTrimmed(out), stderrText = slurpTrimmed(err);
  if (e && e->exitCode == 127 && stderrText.find("cannot execute") != std::string::npos)
    throw Error("cannot run '" + s.sbatch + "': is Slurm installed (sbatch on PATH)?");
  // With --wait, sbatch returns once the array has run, non-zero when a task failed: the array
  // was submitted all the same (its id is on stdout).
  if (!e || (e->exitCode != 0 && stdoutText.empty()))
    throw Error(fmt::format("sbatch failed (exit {}): {}", e ? e->exitCode : -1, stderrText));
  if (e->exitCode != 0)
    warning("sbatch exited {} after submitting job array {}: {}", e->exitCode, stdoutText,
            stderrText.empty() ? "a task failed" : stderrText);
  return stdoutText;
}

}  // namespace musco::batch

#include "batch/scheduler.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "batch/child_process.hpp"
#include "batch/job_hash.hpp"
#include "batch/job_metrics.hpp"
#include "batch/manifest.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace musco::batch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

volatile std::sig_atomic_t interrupted = 0;
extern "C" void onInterrupt(int) { interrupted = 1; }

/// SIGINT and SIGTERM set `interrupted` (without SA_RESTART, so that the wait returns) for the
/// lifetime of this object.
class InterruptHandlers {
 public:
  InterruptHandlers() {
    interrupted = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &oldInt_);
    sigaction(SIGTERM, &action, &oldTerm_);
  }
  ~InterruptHandlers() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }

 private:
  struct sigaction oldInt_ {
  }, oldTerm_{};
};

const char* kStamp = "batch-job.json";
const char* kStdout = "stdout.txt";
const char* kStderr = "stderr.txt";

bool isBatchFile(const std::string& name) {
  return name == kStamp || name == kStdout || name == kStderr;
}

/// Moves `from` to `to`, replacing `to` as one step when it exists (renameat2's
/// RENAME_EXCHANGE; the old result then goes away), so `to` is always a whole result.
void replaceFolder(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (fs::exists(to, ec)) {
    if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(from, ec);
      return;
    }
    // A file system without the exchange: set the old result aside first.
    const fs::path old = from.string() + ".old";
    fs::rename(to, old, ec);
    if (ec) throw Error("cannot replace '" + to.string() + "': " + ec.message());
    fs::rename(from, to, ec);
    if (ec) throw Error("cannot move a job's result to '" + to.string() + "': " + ec.message());
    fs::remove_all(old, ec);
    return;
  }
  fs::rename(from, to, ec);
  if (ec) throw Error("cannot move a job's result to '" + to.string() + "': " + ec.message());
}

std::string lastErrorLine(const fs::path& stderrPath) {
  std::ifstream in(stderrPath);
  std::string line, last, lastError;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    last = line;
    if (line.rfind("error: ", 0) == 0 || line.rfind("internal error: ", 0) == 0) lastError = line;
  }
  return lastError.empty() ? last : lastError;
}

struct Running {
  int job = -1;
  fs::path folder;
  Clock::time_point start;
  std::string hash;
};

class Scheduler {
 public:
  Scheduler(const std::vector<Job>& jobs, const std::vector<int>& selected, const BatchRun& run)
      : jobs_(jobs), selected_(selected), run_(run), records_(jobs.size()) {
    for (int j : selected_) {
      records_[j].name = jobs_[j].name;
      records_[j].command = jobs_[j].command;
    }
    tmp_ = fs::path(run_.results) / ".tmp";
    std::error_code ec;
    fs::create_directories(tmp_, ec);
    if (ec) throw Error("cannot create the results folder '" + run_.results + "': " + ec.message());
    tty_ = ::isatty(STDERR_FILENO);
  }

  std::vector<JobRecord> run() {
    const InterruptHandlers handlers;
    start_ = Clock::now();
    while (true) {
      if (interrupted) break;
      // Until nothing changes: a skipped job may let a job listed before it go on.
      for (bool changed = true; changed;) {
        changed = false;
        markBlocked();
        for (int j : selected_) {
          if (!records_[j].status.empty() || isRunning(j) || !dependenciesReady(j)) continue;
          // Resolved and hashed once, when its dependencies have finished: their outputs, in
          // the folder each one ended in, are its inputs.
          if (!resolved_.count(j)) {
            resolved_[j] = withReferencesResolved(jobs_[j]);
            hashes_[j] = hashJob(resolved_[j], run_.version);
          }
          const std::string& hash = hashes_[j];
          if (upToDate(j, hash)) {
            changed = true;
            report();
          } else if (static_cast<int>(running_.size()) < run_.concurrency) {
            launch(j, hash);
          }
        }
      }
      if (running_.empty()) break;  // nothing runs and nothing can start: all accounted for
      const std::optional<ChildExit> e = waitForChild();
      if (e)
        finish(*e);
      else if (errno == ECHILD)
        throw Error("batch: lost track of its running jobs");
    }
    if (interrupted) stopAll();
    if (run_.progress && tty_) std::fputc('\n', stderr);
    std::vector<JobRecord> out;
    for (int j : selected_) {
      if (records_[j].status.empty()) {
        records_[j].status = "interrupted";
        records_[j].message = "the batch was interrupted before this job finished";
      }
      out.push_back(records_[j]);
    }
    return out;
  }

 private:
  bool isRunning(int j) const {
    for (const auto& [pid, r] : running_)
      if (r.job == j) return true;
    return false;
  }

  /// Every dependency succeeded (or, for run-after-failure, finished, failed or not).
  bool dependenciesReady(int j) const {
    for (int d : jobs_[j].dependencies)
      if (!succeeded(records_[d]) && !(jobs_[j].runAfterFailure && records_[d].status == "failed"))
        return false;
    return true;
  }

  /// "@job/file" → the file in that job's folder, results/<job>/ or, after a failure that a
  /// run-after-failure job reads, results/<job>.failed/.
  Job withReferencesResolved(const Job& job) const {
    Job out = job;
    for (JobArgument& a : out.arguments) {
      const std::string name = referencedJob(a.value);
      if (name.empty()) continue;
      fs::path folder = fs::path(run_.results) / name;
      for (int d : job.dependencies)
        if (jobs_[d].name == name && records_[d].status == "failed")
          folder = folder.string() + ".failed";
      a.value = resolveReference(a.value, folder.string());
    }
    return out;
  }

  void markBlocked() {
    for (bool changed = true; changed;) {
      changed = false;
      for (int j : selected_) {
        if (!records_[j].status.empty()) continue;
        for (int d : jobs_[j].dependencies) {
          const std::string& s = records_[d].status;
          if ((s == "failed" && !jobs_[j].runAfterFailure) || s == "blocked" ||
              s == "interrupted") {
            records_[j].status = "blocked";
            records_[j].message =
                "job '" + jobs_[d].name + "' " + (s == "blocked" ? "was blocked" : s);
            changed = true;
            report();
            break;
          }
        }
      }
    }
  }

  fs::path finalFolder(int j) const { return fs::path(run_.results) / jobs_[j].name; }

  bool upToDate(int j, const std::string& hash) {
    const fs::path folder = finalFolder(j);
    const std::optional<JobRecord> stamp = readStamp((folder / kStamp).string());
    if (!stamp || stamp->hash != hash || stamp->exitCode != 0) return false;
    std::error_code ec;
    for (const std::string& o : stamp->outputs)
      if (!fs::exists(folder / o, ec)) return false;
    JobRecord& r = records_[j];
    r = *stamp;
    r.name = jobs_[j].name;
    r.status = "up-to-date";
    for (std::string& o : r.outputs) o = (folder / o).string();
    return true;
  }

  void launch(int j, const std::string& hash) {
    // A folder left by an earlier batch that was killed: never a result, remove it.
    std::error_code ec;
    const std::string prefix = jobs_[j].name + ".";
    for (const auto& e : fs::directory_iterator(tmp_, ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
    Running r;
    r.job = j;
    r.hash = hash;
    r.folder = tmp_ / (jobs_[j].name + "." + std::to_string(::getpid()));
    fs::create_directories(r.folder, ec);
    if (ec) throw Error("cannot create '" + r.folder.string() + "': " + ec.message());
    r.start = Clock::now();
    // Run inside its folder, outputs named relative to it: what a job writes about its own
    // outputs (a report naming its solution, the log) stays true once the folder has moved.
    // Every input path is absolute (the manifest's folder is).
    const pid_t pid =
        startChild(run_.executable, commandLine(resolved_.at(j), ""), (r.folder / kStdout).string(),
                   (r.folder / kStderr).string(), r.folder.string());
    running_[pid] = r;
    report();
  }

  void finish(const ChildExit& e) {
    const auto it = running_.find(e.pid);
    if (it == running_.end()) return;
    const Running r = it->second;
    running_.erase(it);
    const int j = r.job;
    JobRecord& rec = records_[j];
    rec.exitCode = e.exitCode;
    rec.wallSeconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    rec.peakRssKb = e.peakRssKb;
    rec.hash = r.hash;
    readJobMetrics(resolved_.at(j), r.folder.string(), rec);
    rec.outputs.erase(std::remove_if(rec.outputs.begin(), rec.outputs.end(), isBatchFile),
                      rec.outputs.end());
    ranSeconds_ += rec.wallSeconds;
    ++ran_;
    fs::path folder = finalFolder(j);
    if (e.exitCode == 0) {
      rec.status = "done";
      writeFileAtomically((r.folder / kStamp).string(), toStampJson(rec));
      replaceFolder(r.folder, folder);
      std::error_code ec;
      fs::remove_all(folder.string() + ".failed", ec);  // superseded
    } else {
      rec.status = "failed";
      rec.message = e.signal ? "killed by signal " + std::to_string(e.signal) + " (" +
                                   strsignal(e.signal) + ")"
                             : lastErrorLine(r.folder / kStderr);
      folder = folder.string() + ".failed";
      replaceFolder(r.folder, folder);
    }
    for (std::string& o : rec.outputs) o = (folder / o).string();
    report();
  }

  void stopAll() {
    for (const auto& [pid, r] : running_) ::kill(pid, SIGTERM);
    while (!running_.empty()) {
      const std::optional<ChildExit> e = waitForChild();
      if (!e) {
        if (errno == ECHILD) break;
        continue;
      }
      const auto it = running_.find(e->pid);
      if (it == running_.end()) continue;
      std::error_code ec;
      fs::remove_all(it->second.folder, ec);  // half a result: never kept
      records_[it->second.job].status = "interrupted";
      records_[it->second.job].message = "stopped: the batch was interrupted";
      running_.erase(it);
    }
  }

  void report() {
    if (!run_.progress) return;
    int done = 0, failed = 0, blocked = 0;
    for (int j : selected_) {
      const std::string& s = records_[j].status;
      done += succeeded(records_[j]);
      failed += s == "failed";
      blocked += s == "blocked";
    }
    const int running = static_cast<int>(running_.size());
    const int remaining = static_cast<int>(selected_.size()) - done - failed - blocked - running;
    std::string eta = "?";
    if (ran_ > 0) {
      const double mean = ranSeconds_ / ran_;
      eta = formatDuration(mean * (remaining + 0.5 * running) / std::max(1, run_.concurrency));
    } else if (remaining + running == 0) {
      eta = "0s";
    }
    const std::string line = fmt::format(
        "batch: {} done, {} failed{}, {} running, {} remaining, ETA {} (elapsed {})", done, failed,
        blocked ? fmt::format(", {} blocked", blocked) : "", running, remaining, eta,
        formatDuration(std::chrono::duration<double>(Clock::now() - start_).count()));
    if (line == lastLine_) return;
    lastLine_ = line;
    if (tty_)
      std::fprintf(stderr, "\r%s\033[K", line.c_str());
    else
      std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
  }

  const std::vector<Job>& jobs_;
  const std::vector<int>& selected_;
  const BatchRun& run_;
  std::vector<JobRecord> records_;
  std::map<pid_t, Running> running_;
  std::map<int, Job> resolved_;
  std::map<int, std::string> hashes_;
  fs::path tmp_;
  bool tty_ = false;
  Clock::time_point start_;
  double ranSeconds_ = 0;
  int ran_ = 0;
  std::string lastLine_;
};

}  // namespace

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

std::vector<JobRecord> runJobs(const std::vector<Job>& jobs, const std::vector<int>& selected,
                               const BatchRun& run) {
  return Scheduler(jobs, selected, run).run();
}

}  // namespace musco::batch

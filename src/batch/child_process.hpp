#pragma once
// Child processes of a batch: each job is a separate process of the musco executable, so a job
// that crashes or runs out of memory cannot take the batch down. A child dies with the batch
// (PR_SET_PDEATHSIG), so a killed batch leaves no job running behind it.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace musco::batch {

/// Starts `exe args…` (`exe` found on PATH when it has no '/') in `workingFolder` (empty: this
/// process's) with stdout and stderr written to the two files; throws Error if the process
/// cannot be created.
pid_t startChild(const std::string& exe, const std::vector<std::string>& args,
                 const std::string& stdoutPath, const std::string& stderrPath,
                 const std::string& workingFolder = "");

struct ChildExit {
  pid_t pid = 0;
  int exitCode = -1;  ///< the exit status, or 128 + signal for a child killed by one
  int signal = 0;     ///< the signal that killed it (0: it exited)
  long peakRssKb = 0;
};

/// Waits for child `which` (-1: any); nullopt when a signal interrupted the wait (or there is
/// no such child: errno says which).
std::optional<ChildExit> waitForChild(pid_t which = -1);

/// The path of the running executable (/proc/self/exe), for starting more of itself.
std::string currentExecutable();

}  // namespace musco::batch

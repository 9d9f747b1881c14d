#include "batch/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "common/error.hpp"

namespace musco::batch {

pid_t startChild(const std::string& exe, const std::vector<std::string>& args,
                 const std::string& stdoutPath, const std::string& stderrPath,
                 const std::string& workingFolder) {
  // Everything the child needs is prepared before fork: after it, only async-signal-safe calls.
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int out = ::open(stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = ::open(stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0 || err < 0) {
    const std::string reason = std::strerror(errno);
    if (out >= 0) ::close(out);
    if (err >= 0) ::close(err);
    throw Error("cannot create the log files of a job in '" +
                std::filesystem::path(stdoutPath).parent_path().string() + "': " + reason);
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string reason = std::strerror(errno);
    ::close(out);
    ::close(err);
    throw Error("cannot start a job: fork failed: " + reason);
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the batch died before prctl took effect
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    if (!workingFolder.empty() && ::chdir(workingFolder.c_str()) != 0) ::_exit(127);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::execvp(exe.c_str(), argv.data());
    const char message[] = "batch: cannot execute the program\n";
    (void)!::write(STDERR_FILENO, message, sizeof message - 1);
    ::_exit(127);
  }
  ::close(out);
  ::close(err);
  return pid;
}

std::optional<ChildExit> waitForChild(pid_t which) {
  int status = 0;
  struct rusage usage {};
  const pid_t pid = ::wait4(which, &status, 0, &usage);
  if (pid <= 0) return std::nullopt;
  ChildExit e;
  e.pid = pid;
  e.peakRssKb = usage.ru_maxrss;
  if (WIFEXITED(status)) {
    e.exitCode = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    e.signal = WTERMSIG(status);
    e.exitCode = 128 + e.signal;
  }
  return e;
}

std::string currentExecutable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the musco executable (/proc/self/exe): " + ec.message());
  return path.string();
}

}  // namespace musco::batch

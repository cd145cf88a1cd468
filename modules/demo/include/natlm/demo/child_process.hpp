#pragma once
// A child process with its standard output on a pipe (the robots of `natlm demo`). The child gets
// PR_SET_PDEATHSIG = SIGKILL before exec, so it never outlives the parent, and the destructor ends a
// child still running (SIGTERM, then SIGKILL after a grace period) and reaps it.
#include <string>
#include <sys/types.h>
#include <vector>

namespace natlm::demo {

class ChildProcess {
 public:
  /// fork + exec of `exe` with `args` (argv[0] = exe). stderr goes to `stderr_path` (appended), or
  /// is inherited when empty. Throws std::runtime_error naming what failed.
  ChildProcess(const std::string& exe, const std::vector<std::string>& args, const std::string& stderr_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// The read end of the stdout pipe; -1 once it reached end of file.
  [[nodiscard]] int fd() const { return fd_; }
  /// Reads what is available without blocking and appends complete lines to `out`. False at EOF.
  bool readLines(std::vector<std::string>& out);
  /// Reaps the child if it has exited (non-blocking); true once it has.
  bool poll();
  /// Exit code (128 + signal for a signalled child); valid once poll() returned true.
  [[nodiscard]] int exitCode() const { return exit_code_; }
  [[nodiscard]] bool exited() const { return exited_; }
  [[nodiscard]] pid_t pid() const { return pid_; }
  /// Sends SIGTERM; waits up to `grace_ms`, then SIGKILL; reaps.
  void stop(int grace_ms);

 private:
  pid_t pid_ = -1;
  int fd_ = -1;
  bool exited_ = false;
  int exit_code_ = -1;
  std::string partial_;
};

/// This executable's path (/proc/self/exe).
std::string selfExecutable();

}  // namespace natlm::demo

// A program run by a test (a broker, a proxy in a process of its own that the test kills): started
// without a shell, its standard output read line by line with a deadline, stopped within a bound.
// For tests and benchmarks only.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace rapteam::net::testing {

/// Where a child's standard output and error go.
enum class ChildOutput {
  Inherit,  ///< this process's
  Capture,  ///< standard output to a pipe read by read_line(); standard error this process's
  Discard,  ///< both to /dev/null (a program that logs to a file)
};

class ChildProcess {
 public:
  /// Starts `argv[0]` (a path, or a name looked up on PATH) with `argv`, and no file descriptors
  /// of this process but the standard ones. It is killed (SIGKILL) when the thread that started it
  /// ends (PR_SET_PDEATHSIG), so that a crashed test leaves no broker behind: start children from
  /// a thread that outlives them. Throws std::runtime_error if it cannot be
  /// started.
  explicit ChildProcess(std::vector<std::string> argv, ChildOutput output = ChildOutput::Inherit);
  /// stop()s it if it is still running.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }

  /// The next line of its standard output (without the newline), or nullopt if none came within
  /// `timeout` or the output ended.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);

  /// Whether it is still running (reaps it if it ended).
  bool running();
  /// Sends `signal` (SIGKILL: killed without a chance to say goodbye).
  void kill(int signal);
  /// Waits at most `timeout` for it to end; its wait status, or nullopt if it still runs.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  /// SIGTERM, then SIGKILL if it has not ended within `grace`; waits until it ended. Its wait
  /// status (or that of its earlier end).
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string buffer_;
  std::optional<int> status_;
};

/// Runs `argv` to its end (at most `timeout`, then killed) and returns its wait status; throws
/// std::runtime_error if it did not end in time. For setup commands (mosquitto_passwd, openssl).
int run_to_end(std::vector<std::string> argv,
               std::chrono::milliseconds timeout = std::chrono::milliseconds(30000));

}  // namespace rapteam::net::testing

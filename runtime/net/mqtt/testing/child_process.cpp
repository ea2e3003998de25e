#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/net/testing/child_process.hpp>

extern char** environ;

namespace rapteam::net::testing {

namespace {

using Clock = std::chrono::steady_clock;

std::string error_text(int error) {
  return std::strerror(error);
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, bool capture_stdout) {
  if (argv.empty())
    throw std::runtime_error("ChildProcess: no program given");
  std::vector<char*> args;
  for (auto& arg : argv)
    args.push_back(arg.data());
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  int pipe_fds[2] = {-1, -1};
  if (capture_stdout) {
    if (pipe2(pipe_fds, O_CLOEXEC) != 0)
      throw std::runtime_error("ChildProcess: pipe: " + error_text(errno));
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  }
  // Nothing but the standard streams: a child that kept a copy of, say, a test's MQTT socket
  // would keep that connection open after the test closed it.
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
  const int rc = posix_spawnp(&pid_, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (capture_stdout)
    ::close(pipe_fds[1]);
  if (rc != 0) {
    if (capture_stdout)
      ::close(pipe_fds[0]);
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + error_text(rc));
  }
  stdout_fd_ = pipe_fds[0];
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_)
    stop();
  if (stdout_fd_ >= 0)
    ::close(stdout_fd_);
}

std::optional<std::string> ChildProcess::read_line(std::chrono::milliseconds timeout) {
  if (stdout_fd_ < 0)
    return std::nullopt;
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (const auto newline = buffer_.find('\n'); newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0)
      return std::nullopt;
    pollfd fd{stdout_fd_, POLLIN, 0};
    const int ready = ::poll(&fd, 1, static_cast<int>(left));
    if (ready < 0 && errno == EINTR)
      continue;
    if (ready <= 0)
      return std::nullopt;
    char chunk[4096];
    const ssize_t n = ::read(stdout_fd_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return std::nullopt;  // the output ended
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

bool ChildProcess::running() {
  if (pid_ <= 0 || status_)
    return false;
  int status = 0;
  const pid_t done = ::waitpid(pid_, &status, WNOHANG);
  if (done == pid_)
    status_ = status;
  return !status_;
}

void ChildProcess::kill(int signal) {
  if (running())
    ::kill(pid_, signal);
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  // waitpid has no timeout: poll it, in short steps, up to the bound.
  const auto deadline = Clock::now() + timeout;
  while (running()) {
    if (Clock::now() >= deadline)
      return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  if (pid_ <= 0)
    return 0;
  kill(SIGTERM);
  if (!wait(grace)) {
    kill(SIGKILL);
    int status = 0;
    if (::waitpid(pid_, &status, 0) == pid_)
      status_ = status;
  }
  return status_.value_or(0);
}

int run_to_end(std::vector<std::string> argv, std::chrono::milliseconds timeout) {
  const std::string program = argv.empty() ? std::string() : argv.front();
  ChildProcess child(std::move(argv));
  if (const auto status = child.wait(timeout))
    return *status;
  child.stop(std::chrono::milliseconds(1000));
  throw std::runtime_error(program + " did not end within " + std::to_string(timeout.count()) +
                           " ms");
}

}  // namespace rapteam::net::testing

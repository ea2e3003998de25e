#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/net/testing/child_process.hpp>

namespace rapteam::net::testing {

namespace {

using Clock = std::chrono::steady_clock;

std::string error_text(int error) {
  return std::strerror(error);
}

// `name` itself if it has a slash, else the first executable of that name on PATH (else `name`,
// for exec to fail on).
std::string find_on_path(const std::string& name) {
  if (name.find('/') != std::string::npos)
    return name;
  if (const char* path = std::getenv("PATH")) {
    const std::string dirs = path;
    std::size_t start = 0;
    while (start <= dirs.size()) {
      const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
      const std::string candidate = dirs.substr(start, colon - start) + "/" + name;
      if (colon > start && ::access(candidate.c_str(), X_OK) == 0)
        return candidate;
      start = colon + 1;
    }
  }
  return name;
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, ChildOutput output) {
  if (argv.empty())
    throw std::runtime_error("ChildProcess: no program given");
  // Everything the child needs is made before fork(): between fork() and exec() a child of a
  // threaded process may only make async-signal-safe calls.
  const std::string program = find_on_path(argv[0]);
  std::vector<char*> args;
  for (auto& arg : argv)
    args.push_back(arg.data());
  args.push_back(nullptr);
  int out_pipe[2] = {-1, -1};
  if (output == ChildOutput::Capture && ::pipe2(out_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error("ChildProcess: pipe: " + error_text(errno));
  int exec_pipe[2] = {-1, -1};  // the child writes errno here if exec fails; closes on success
  if (::pipe2(exec_pipe, O_CLOEXEC) != 0)
    throw std::runtime_error("ChildProcess: pipe: " + error_text(errno));
  const pid_t parent = ::getpid();

  pid_ = ::fork();
  if (pid_ < 0)
    throw std::runtime_error("ChildProcess: fork: " + error_text(errno));
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent)
      ::_exit(127);  // the parent died before prctl took effect
    if (output == ChildOutput::Capture)
      ::dup2(out_pipe[1], STDOUT_FILENO);
    if (output == ChildOutput::Discard) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
    }
    // No other descriptor: a child holding a copy of, say, a test's MQTT socket would keep that
    // connection open after the test closed it. The exec pipe closes itself on exec.
    ::close_range(STDERR_FILENO + 1, static_cast<unsigned>(exec_pipe[1]) - 1, 0);
    ::close_range(static_cast<unsigned>(exec_pipe[1]) + 1, ~0U, 0);
    ::execv(program.c_str(), args.data());
    const int error = errno;
    (void)!::write(exec_pipe[1], &error, sizeof error);
    ::_exit(127);
  }
  ::close(exec_pipe[1]);
  if (output == ChildOutput::Capture) {
    ::close(out_pipe[1]);
    stdout_fd_ = out_pipe[0];
  }
  int error = 0;
  ssize_t n = 0;
  do {
    n = ::read(exec_pipe[0], &error, sizeof error);
  } while (n < 0 && errno == EINTR);
  ::close(exec_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof error)) {
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + error_text(error));
  }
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
  ChildProcess child(std::move(argv), ChildOutput::Inherit);
  if (const auto status = child.wait(timeout))
    return *status;
  child.stop(std::chrono::milliseconds(1000));
  throw std::runtime_error(program + " did not end within " + std::to_string(timeout.count()) +
                           " ms");
}

}  // namespace rapteam::net::testing

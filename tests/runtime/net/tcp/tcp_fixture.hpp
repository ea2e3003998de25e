// What the TCP link tests share: a log that keeps its lines, a bounded way to run the io_context
// until something happened, frames to send, and the team's keys made at test time (never
// committed) in a folder of the test's own.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <rapteam/interfaces/log_sink.hpp>
#include <rapteam/net/tcp_link.hpp>
#include <rapteam/net/team_keys.hpp>
#include <rapteam/wire/frame.hpp>

namespace rapteam::net::tcp_test {

struct LogLine {
  LogLevel level;
  std::string proxy;
  std::string text;
};

class KeptLog final : public LogSink {
 public:
  void write(LogLevel level, std::string_view proxy, std::string_view text) override {
    lines.push_back({level, std::string(proxy), std::string(text)});
  }
  /// Lines at Warning or above that contain `part`.
  std::size_t warnings_with(const std::string& part) const {
    std::size_t n = 0;
    for (const auto& line : lines)
      n += line.level >= LogLevel::Warning && line.text.find(part) != std::string::npos;
    return n;
  }
  std::string all() const {
    std::string text;
    for (const auto& line : lines)
      text += "[" + line.proxy + "] " + line.text + "\n";
    return text;
  }
  std::vector<LogLine> lines;
};

/// Runs `io` until `done()` holds or `limit` passes; true if it holds. Every network test waits
/// through this: bounded in time, never a fixed sleep.
inline bool run_until(boost::asio::io_context& io, const std::function<bool()>& done,
                      std::chrono::milliseconds limit = std::chrono::seconds(20)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!done()) {
    if (std::chrono::steady_clock::now() >= deadline)
      return false;
    io.restart();
    io.run_for(std::chrono::milliseconds(5));
  }
  return true;
}

/// Runs `io` for `span`, for "nothing arrives" checks (after what must happen has happened).
inline void run_for(boost::asio::io_context& io, std::chrono::milliseconds span) {
  io.restart();
  io.run_for(span);
}

/// A Data frame from `from` to `to` numbered `seq`, carrying a RoleProgress that says so too.
inline wire::Frame data_frame(const RapId& from, const RapId& to, std::uint64_t seq) {
  wire::Frame frame;
  frame.kind = wire::FrameKind::Data;
  frame.from = from;
  frame.to = to;
  frame.incarnation = 7;
  frame.seq = seq;
  msg::RoleProgress progress;
  progress.plan = "Fight Fire[location=b3]";
  progress.label = "Primary";
  progress.holder = from;
  progress.progress = static_cast<double>(seq % 100) / 100.0;
  frame.message = Message{from, to, progress};
  return frame;
}

/// Whether `frame` is data_frame(from, to, seq), message and all, as it arrived.
inline ::testing::AssertionResult is_data_frame(const wire::Frame& frame, const RapId& from,
                                                const RapId& to, std::uint64_t seq) {
  const wire::Frame want = data_frame(from, to, seq);
  if (frame.kind != want.kind || frame.from != from || frame.to != to || frame.seq != seq ||
      frame.incarnation != want.incarnation || !frame.message)
    return ::testing::AssertionFailure() << "not Data " << from << "->" << to << " #" << seq;
  const auto* got = std::get_if<msg::RoleProgress>(&frame.message->body);
  const auto& expected = std::get<msg::RoleProgress>(want.message->body);
  if (got == nullptr || frame.message->from != from || frame.message->to != to ||
      got->plan != expected.plan || got->label != expected.label ||
      got->holder != expected.holder || got->progress != expected.progress ||
      got->done != expected.done)
    return ::testing::AssertionFailure() << "its message is not the one sent";
  return ::testing::AssertionSuccess();
}

/// A plain TCP config (the tests of framing and connection handling; TLS has its own).
inline TcpLinkConfig plain_config(LogSink* log) {
  TcpLinkConfig config;
  config.security = TcpLinkConfig::Security::PlainForLoopbackBenchmarks;
  config.log = log;
  config.reconnect_initial = std::chrono::milliseconds(10);
  config.reconnect_max = std::chrono::milliseconds(100);
  return config;
}

/// A fresh folder for one test's files, removed at the end.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::path(::testing::TempDir()) /
              ("rapteam_tcp_" + std::to_string(::getpid()) + "_" + name)) {
    std::filesystem::remove_all(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace rapteam::net::tcp_test

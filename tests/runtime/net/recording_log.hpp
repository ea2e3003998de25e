// A LogSink that keeps every line, for tests that assert what was logged.
#pragma once

#include <string>
#include <vector>

#include <rapteam/interfaces/log_sink.hpp>

namespace rapteam::net::testing {

class RecordingLog final : public LogSink {
 public:
  void write(LogLevel, std::string_view proxy, std::string_view text) override {
    lines.push_back(std::string(proxy) + ": " + std::string(text));
  }
  bool contains(std::string_view piece) const {
    for (const auto& line : lines) {
      if (line.find(piece) != std::string::npos) {
        return true;
      }
    }
    return false;
  }
  std::vector<std::string> lines;
};

}  // namespace rapteam::net::testing

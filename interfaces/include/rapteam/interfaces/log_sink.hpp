// Where a proxy's log lines go. Injected like every other seam; the runtime ships only
// NullLogSink (below), the default. A program that wants the lines implements LogSink itself (as
// examples/01_fight_fire.cpp does, printing them).
#pragma once

#include <string_view>

namespace rapteam {

enum class LogLevel { Debug, Info, Warning, Error };

class LogSink {
 public:
  virtual ~LogSink() = default;
  /// One line from `proxy` (a RAP id, or empty for the team as a whole).
  virtual void write(LogLevel level, std::string_view proxy, std::string_view text) = 0;
};

/// Discards everything: the default when nobody asked for a log.
class NullLogSink final : public LogSink {
 public:
  void write(LogLevel, std::string_view, std::string_view) override {}
};

}  // namespace rapteam

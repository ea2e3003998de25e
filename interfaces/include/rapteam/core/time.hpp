// Time as the runtime sees it: a duration since the start of a run (simulated or real). Nothing in
// the runtime reads a wall clock; time always comes from an injected Executor.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

namespace rapteam {

/// Durations are microseconds: fine enough for network latency, wide enough for years.
using Duration = std::chrono::microseconds;

/// The epoch every TimePoint counts from: the start of the run.
struct RunClock {
  using rep = Duration::rep;
  using period = Duration::period;
  using duration = Duration;
  using time_point = std::chrono::time_point<RunClock, Duration>;
  static constexpr bool is_steady = true;
};

using TimePoint = RunClock::time_point;

/// The longest duration, in seconds, that input (plans, rosters, plan tests, parameters) may ask
/// for: a billion seconds (about 31 years), far inside what a Duration holds (about 292,000
/// years) and above any sensible setting.
inline constexpr double kMaxInputSeconds = 1e9;

/// Seconds from input as a Duration, rounded to the microsecond; nullopt if `s` is not finite or
/// its magnitude exceeds kMaxInputSeconds (converting such a value is undefined behaviour, and
/// INF or 1e13 used to come out as "at once"). Every place where seconds read from input become a
/// Duration goes through this, and reports the nullopt as an error.
constexpr std::optional<Duration> checked_seconds(double s) {
  if (!(s >= -kMaxInputSeconds && s <= kMaxInputSeconds)) {  // also false for NaN
    return std::nullopt;
  }
  return Duration(static_cast<Duration::rep>(s * 1e6 + (s >= 0 ? 0.5 : -0.5)));
}

/// Seconds (possibly fractional) as a Duration, rounded to the microsecond: for the program's own
/// values. Never undefined: NaN is zero, and values beyond kMaxInputSeconds saturate there (input
/// uses checked_seconds() and refuses them instead).
constexpr Duration seconds(double s) {
  if (!(s == s)) {
    return Duration::zero();
  }
  return *checked_seconds(s < -kMaxInputSeconds  ? -kMaxInputSeconds
                          : s > kMaxInputSeconds ? kMaxInputSeconds
                                                 : s);
}

/// A duration in seconds, for printing and JSON.
constexpr double to_seconds(Duration d) {
  return static_cast<double>(d.count()) / 1e6;
}
constexpr double to_seconds(TimePoint t) {
  return to_seconds(t.time_since_epoch());
}

/// "12.5s": for log lines and error messages.
inline std::string format_duration(Duration d) {
  char text[32];
  std::snprintf(text, sizeof text, "%gs", to_seconds(d));
  return text;
}

}  // namespace rapteam

#include <array>

#include <rapteam/proxy/event_journal.hpp>

namespace rapteam::proxy {

namespace {

// In the order of Event::Kind; these are the names a journal stores, so they never change.
constexpr std::array<std::string_view, 17> kNames = {
    "message",  "peer-failed", "peer-back", "observation", "injected", "answer",
    "progress", "done",        "give-up",   "capability",  "state",    "rap-failed",
    "assign",   "drop",        "decide",    "leave",       "timer"};

}  // namespace

std::string_view to_string(Event::Kind kind) {
  return kNames[static_cast<std::size_t>(kind)];
}

std::optional<Event::Kind> event_kind(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) {
      return static_cast<Event::Kind>(i);
    }
  }
  return std::nullopt;
}

}  // namespace rapteam::proxy

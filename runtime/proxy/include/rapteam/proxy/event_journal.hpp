// The inputs a proxy handles, one at a time, and the seam through which it makes them durable
// (issue 14, docs/journal.md). A proxy's state is a function of its inputs in order - a message, a
// call from its RAP, a timer firing, a teammate's proxy failing or coming back, a belief injected,
// a clean leave - each handled at a time of its executor's clock. An EventJournal records each
// input, with the messages its handling is about to send, before the proxy acts on any of its
// effects (write-ahead); a proxy started on a journal that holds inputs replays them, its effects
// muted, and comes back in the state it had. The SQLite implementation is rapteam::journal.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/core/termination.hpp>
#include <rapteam/core/time.hpp>
#include <rapteam/interfaces/message.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/state/blackboard.hpp>

namespace rapteam::proxy {

/// One input of a proxy. A flat record: `kind` says which fields mean something.
struct Event {
  enum class Kind : std::uint8_t {
    Message,      ///< `message` arrived from a teammate
    PeerFailed,   ///< the transport believes `peer`'s proxy failed
    PeerBack,     ///< `peer`'s proxy answers again
    Observation,  ///< RapContext::observe(`belief`)
    Injected,     ///< Proxy::inject(`belief`, `origin`)
    Answer,       ///< RapContext::answer(`offer`, `accept`)
    Progress,     ///< RapContext::progress(`role`, `value`)
    Done,         ///< RapContext::done(`role`)
    GiveUp,       ///< RapContext::give_up(`role`, `text`)
    Capability,   ///< RapContext::report_capability(`text`, `value`)
    State,        ///< RapContext::report_state(`fields`)
    RapFailed,    ///< RapContext::failed(`text`)
    Assign,       ///< RapContext::assign(`role`, `peer`)
    Drop,         ///< RapContext::drop(`role`)
    Decide,       ///< RapContext::decide(`text` = plan, `end`)
    Leave,        ///< Proxy::leave(`text`)
    Timer,        ///< the proxy's timer number `timer` fired
  };
  Kind kind = Kind::Message;
  TimePoint at{};  ///< when the proxy handled it (its executor's clock)
  std::optional<Message> message;
  Belief belief;
  state::Origin origin = state::Origin::Rap;
  RapId peer;
  OfferId offer = 0;
  bool accept = false;
  RoleRef role;
  double value = 0.0;
  std::string text;
  std::vector<Field> fields;
  std::optional<Termination> end;
  /// The proxy's own number for a timer (1, 2, ... in the order it set them): the same inputs
  /// replayed set the same timers with the same numbers.
  std::uint64_t timer = 0;
  friend bool operator==(const Event&, const Event&) = default;
};

/// The name of an event kind ("message", "timer", ...), as the journal stores it.
std::string_view to_string(Event::Kind kind);
/// The kind named `name`, or none.
std::optional<Event::Kind> event_kind(std::string_view name);

/// What a journal holds when a proxy starts on it.
struct JournalContents {
  std::vector<Event> events;  ///< every committed input, in the order handled
  /// The messages the last event was to send, when the journal cannot tell that they were handed
  /// to the transport (the proxy stopped between the commit and the sends): sent again on start.
  std::vector<Message> unsent;
};

/// Where a proxy makes its inputs durable. Every call happens on the proxy's executor.
class EventJournal {
 public:
  virtual ~EventJournal() = default;
  /// Everything committed so far; called once, when the proxy starts.
  virtual JournalContents load() = 0;
  /// `event` was handled (its state changes settled in memory) and is about to act: `outbox` are
  /// the messages it sends, in order. Durable when it returns; the proxy acts only then. A throw
  /// leaves the event uncommitted and the proxy acts on nothing of it.
  virtual void commit(const Event& event, const std::vector<Message>& outbox) = 0;
  /// The messages of the last committed event were handed to the transport. Called only after a
  /// commit whose outbox was not empty.
  virtual void sent() = 0;
};

}  // namespace rapteam::proxy

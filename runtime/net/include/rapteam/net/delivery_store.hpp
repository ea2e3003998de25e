// The hook through which a ReliableTransport keeps one local proxy's delivery state durable
// (issue 14, docs/journal.md, "The transport's delivery state"): what it numbered and sent on each
// link and what it has not had acknowledged yet, and how far it delivered what each peer sent, so
// that a process killed and started again resends what was not acknowledged and takes what was
// already delivered for the duplicate it is. The net layer defines the interface;
// rapteam::journal::SqliteJournal implements it in the proxy's journal, so that a delivery and the
// input it made are one transaction. Every call happens on the transport's executor.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <rapteam/interfaces/message.hpp>

namespace rapteam::net {

/// What a store kept of one local proxy's links.
struct DeliveryState {
  struct Link {
    RapId peer;
    // Outgoing: the next number on the link, and the messages numbered next_seq - unacked.size()
    // .. next_seq - 1 (without a gap, in order) that were not acknowledged.
    std::uint64_t next_seq = 1;
    std::vector<std::pair<std::uint64_t, Message>> unacked;
    // Incoming: the peer's run whose messages were delivered (0: none yet), and the next number
    // expected from it (everything below was delivered).
    std::uint64_t incarnation = 0;
    std::uint64_t expected = 1;
    /// The proxy believed the peer failed when it stopped (its last word on it was Failed): the
    /// transport reports Back when the peer is heard again, as it would have.
    bool failed = false;
  };
  std::vector<Link> links;
};

class DeliveryStore {
 public:
  virtual ~DeliveryStore() = default;

  /// The state kept for the transport running as `incarnation`. A store that kept the outgoing
  /// state of another incarnation gives it up (its numbers mean nothing to the peers now) and
  /// keeps the incoming state; from now on it records for `incarnation`. Called at attach.
  virtual DeliveryState open(std::uint64_t incarnation) = 0;

  /// `message` was numbered `seq` on the link to `peer`. The transport does not transmit it before
  /// flush() returned (write-ahead); the store may make it durable earlier, with other writes.
  virtual void sending(const RapId& peer, std::uint64_t seq, const Message& message) = 0;
  /// The message numbered `seq` from `peer`'s run `incarnation` is being delivered to the proxy
  /// (the handler runs next). Durable before any frame acknowledges it: with the input the proxy
  /// commits for it, or at the latest in flush().
  virtual void delivering(const RapId& peer, std::uint64_t incarnation, std::uint64_t seq) = 0;
  /// `peer` acknowledged every message up to `seq`. Need not be durable (a message recorded as
  /// unacknowledged is only sent once more, and its receiver drops the duplicate).
  virtual void acknowledged(const RapId& peer, std::uint64_t seq) = 0;
  /// Makes what sending() and delivering() told durable. Called before every frame the transport
  /// transmits for this proxy; cheap when nothing is new.
  virtual void flush() = 0;
};

}  // namespace rapteam::net

// What travels between two proxies' processes: a Frame. A frame is either a proxy's Message
// (Data), the receipt of messages (Ack), a sign of life (Heartbeat), or the opening and closing
// of a link (Hello, Bye). The bytes of a frame are defined in interfaces/wire-format.md; the
// codec (codec.hpp) is the one place that turns frames into bytes and back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <rapteam/interfaces/message.hpp>

namespace rapteam::wire {

/// The wire format's version. A frame of another version is refused (DecodeError).
inline constexpr std::uint32_t kVersion = 1;

enum class FrameKind : std::uint8_t {
  Hello,      ///< opens a link: `from` names the sending proxy, `incarnation` its current run,
              ///< `seq` where its numbering on the link stands
  Data,       ///< carries `message`, numbered `seq` on the link from `from` to `to`
  Ack,        ///< `ack`: every Data frame with seq <= ack on the link to the sender arrived
  Heartbeat,  ///< a sign of life; also carries the latest `ack` and, like Hello, `seq`
  Bye,        ///< the sender is leaving on purpose (not a failure)
};

/// The limits a decoder enforces before it allocates; a frame over any of them is refused.
struct Limits {
  std::size_t max_frame_bytes = std::size_t{1} << 20;    ///< 1 MiB: the largest encoded frame
  std::size_t max_string_bytes = std::size_t{64} << 10;  ///< 64 KiB: the longest string
  std::size_t max_items = 65536;                         ///< the longest array or map
  std::size_t max_depth = 16;                            ///< the deepest nesting
};

struct Frame {
  FrameKind kind = FrameKind::Data;
  RapId from;  ///< the sending proxy
  RapId to;    ///< the receiving proxy
  /// Which run of `from` sent it: a proxy that restarts picks a new incarnation, so that its
  /// receivers start its sequence numbers again instead of taking them for duplicates.
  std::uint64_t incarnation = 0;
  /// Data: 1, 2, 3, ... per (from, to, incarnation). Hello and Heartbeat: the first number on the
  /// link from `from` to `to` not yet acknowledged (the next to be sent if all were), so that a
  /// receiver that has no state for this incarnation (it restarted) knows where to start. Ack and
  /// Bye: 0.
  std::uint64_t seq = 0;
  std::uint64_t ack = 0;  ///< cumulative acknowledgement of the reverse direction; 0: none yet
  std::optional<Message> message;  ///< Data only

  friend bool operator==(const Frame&, const Frame&) = default;
};

/// Why bytes are not a frame: over a limit, an unknown version or type, a missing or mistyped
/// field, or not the encoding at all. what() says which, for the log.
class DecodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rapteam::wire

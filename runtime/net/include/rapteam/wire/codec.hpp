// The codec of the wire format (interfaces/wire-format.md): frames to bytes and back, and the
// length-prefixed framing of a byte stream (TCP). A datagram-like link (an MQTT message) carries
// one encoded frame without the prefix, or a batch of prefixed ones (rapteam/net/mqtt_batch.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/wire/frame.hpp>

namespace rapteam::wire {

/// The wire name of a frame kind ("hello", "data", "ack", "heartbeat", "bye"), for logs.
std::string_view to_string(FrameKind kind);

/// The bytes of one frame (no length prefix). Throws DecodeError if the frame could not be
/// decoded within `limits` (too large), so that nothing is sent that a receiver must refuse.
std::string encode(const Frame& frame, const Limits& limits = {});

/// The frame in `bytes`. Throws DecodeError (with the reason) for anything that is not one
/// valid frame within `limits`; never reads past `bytes`, never allocates more than the limits.
Frame decode(std::string_view bytes, const Limits& limits = {});

/// `encode(frame)` preceded by its length as a 4-byte big-endian unsigned integer.
std::string encode_for_stream(const Frame& frame, const Limits& limits = {});

/// The length prefix of the stream framing, for a framing over it (an MQTT batch): its size,
/// appending one for `length` bytes (at most 2^32 - 1), and reading one from the first
/// kStreamPrefixBytes of `bytes` (the caller checks there are that many).
inline constexpr std::size_t kStreamPrefixBytes = 4;
void append_stream_prefix(std::string& out, std::size_t length);
std::size_t read_stream_prefix(std::string_view bytes);

/// Cuts a byte stream into frames. Feed it bytes as they arrive; it returns the frames completed.
/// Throws DecodeError on a length over limits.max_frame_bytes (before buffering it) or a frame
/// that does not decode; the stream is unusable after that (the link closes the connection).
class StreamDecoder {
 public:
  explicit StreamDecoder(Limits limits = {}) : limits_(limits) {}

  std::vector<Frame> feed(std::string_view bytes);

  /// Bytes received that are not yet a whole frame.
  std::size_t buffered() const { return buffer_.size(); }

 private:
  Limits limits_;
  std::string buffer_;
};

}  // namespace rapteam::wire

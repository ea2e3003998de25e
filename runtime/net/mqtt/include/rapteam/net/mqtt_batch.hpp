// The payload of an MQTT message on a proxy's inbox (interfaces/wire-format.md, "Framing"): one
// frame, or a batch of the frames one proxy sent another in one turn of its event loop, so that
// the broker routes one message (and QoS 1 acknowledges it once each way) for all of them.
//
//   one frame  the frame's CBOR item alone (wire::encode): its first byte is a CBOR map's,
//              0xa0-0xbf
//   a batch    two or more frames, each as on a byte stream: a 4-byte big-endian length, then
//              that many bytes of the frame's CBOR item, back to back to the end of the payload.
//              Its first byte is the high byte of the first length, 0x00: only frames under 2^24
//              bytes (16 MiB) go into batches
//
// A receiver tells them apart by the first byte alone: 0x00 is a batch, anything else one frame.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/wire/frame.hpp>

namespace rapteam::net::mqtt {

/// The largest encoded frame that may go into a batch; a larger one goes alone (so that the
/// first byte of a batch, the high byte of a length, is always 0).
inline constexpr std::size_t kLargestBatchedFrame = (std::size_t{1} << 24) - 1;

/// The payloads that carry `frames` (each one encoded frame, wire::encode, in the order sent),
/// in order: as few as hold them in batches of at most `max_payload_bytes` each (the frame limit,
/// wire::Limits::max_frame_bytes, so that no message is larger than the largest frame). A frame
/// that fits no batch with its neighbours goes alone, as one frame; so does a lone frame.
std::vector<std::string> pack(std::vector<std::string> frames, std::size_t max_payload_bytes);

/// The frames in one payload, in order. Throws wire::DecodeError, saying why, if the payload is
/// not one frame nor a batch of whole frames, each within `limits`, or if a batch is larger than
/// limits.max_frame_bytes: a payload is taken whole or not at all.
std::vector<wire::Frame> unpack(std::string_view payload, const wire::Limits& limits);

}  // namespace rapteam::net::mqtt

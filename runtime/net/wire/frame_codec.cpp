// Frames to CBOR and back (interfaces/wire-format.md, "Frames").
#include <array>
#include <cstdint>
#include <string>

#include <rapteam/core/did_you_mean.hpp>
#include <rapteam/wire/codec.hpp>

#include "limited_parse.hpp"
#include "message_codec.hpp"
#include "reader.hpp"

namespace rapteam::wire {
namespace {

using nlohmann::json;

constexpr std::array<std::string_view, 5> kKindNames = {"hello", "data", "ack", "heartbeat", "bye"};

// What a frame must be besides well-typed, checked alike on both sides, so that an encoder never
// sends what a decoder refuses: a Data frame carries a message from the frame's sender to its
// receiver and is numbered from 1; no other kind carries a message, and Ack and Bye no number.
void check_shape(const Frame& f, const char* side) {
  auto refuse = [side](const std::string& why) { throw DecodeError(side + why); };
  if (f.kind == FrameKind::Data) {
    if (!f.message) {
      refuse("a data frame without a message");
    }
    if (f.seq == 0) {
      refuse("a data frame numbered 0 (data frames are numbered from 1)");
    }
    if (f.message->from != f.from || f.message->to != f.to) {
      refuse("a data frame whose message is from \"" + f.message->from + "\" to \"" +
             f.message->to + "\" but travels from \"" + f.from + "\" to \"" + f.to + "\"");
    }
  } else {
    if (f.message) {
      refuse("a " + std::string(to_string(f.kind)) + " frame with a message (only data has one)");
    }
    if (f.seq != 0 && (f.kind == FrameKind::Ack || f.kind == FrameKind::Bye)) {
      refuse("a " + std::string(to_string(f.kind)) + " frame with seq " + std::to_string(f.seq) +
             " (only data, hello and heartbeat frames carry one)");
    }
  }
}

}  // namespace

std::string_view to_string(FrameKind kind) {
  return kKindNames[static_cast<std::size_t>(kind)];
}

std::string encode(const Frame& frame, const Limits& limits) {
  check_shape(frame, "cannot encode: ");
  json doc{{"version", kVersion}, {"kind", to_string(frame.kind)},    {"from", frame.from},
           {"to", frame.to},      {"incarnation", frame.incarnation}, {"seq", frame.seq},
           {"ack", frame.ack}};
  if (frame.message) {
    doc["message"] = detail::message_to_json(frame.message->body);
  }
  detail::check_limits(doc, limits);
  std::string bytes;
  json::to_cbor(doc, bytes);
  if (bytes.size() > limits.max_frame_bytes) {
    throw DecodeError("cannot encode: a frame of " + std::to_string(bytes.size()) +
                      " bytes is over the limit of " + std::to_string(limits.max_frame_bytes));
  }
  return bytes;
}

Frame decode(std::string_view bytes, const Limits& limits) {
  json doc = detail::parse_limited(bytes, limits);
  detail::MapReader r(doc, "");
  // The version first: a frame of another version may have other fields, and the reason to give
  // is the version, not a field this one does not know.
  std::uint64_t version = r.u64("version");
  if (version != kVersion) {
    throw DecodeError("unsupported wire version " + std::to_string(version) +
                      " (this build speaks version " + std::to_string(kVersion) + ")");
  }
  Frame f;
  std::string kind = r.text("kind");
  std::size_t k = 0;
  while (k < kKindNames.size() && kKindNames[k] != kind) {
    ++k;
  }
  if (k == kKindNames.size()) {
    auto hint =
        did_you_mean(kind, std::vector<std::string_view>(kKindNames.begin(), kKindNames.end()));
    throw DecodeError("kind: unknown frame kind \"" + kind + "\"" +
                      (hint ? "; did you mean \"" + *hint + "\"?" : std::string()));
  }
  f.kind = static_cast<FrameKind>(k);
  f.from = r.text("from");
  f.to = r.text("to");
  f.incarnation = r.u64("incarnation");
  f.seq = r.u64("seq");
  f.ack = r.u64("ack");
  if (const json* message = r.optional("message")) {
    f.message = Message{f.from, f.to, detail::message_from_json(*message, "message")};
  }
  r.done();
  check_shape(f, "");
  return f;
}

}  // namespace rapteam::wire

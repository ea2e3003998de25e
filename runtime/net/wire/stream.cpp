// The length-prefixed framing of a byte stream (interfaces/wire-format.md, "Framing").
#include <cstdint>
#include <string>

#include <rapteam/wire/codec.hpp>

namespace rapteam::wire {

void append_stream_prefix(std::string& out, std::size_t length) {
  const auto n = static_cast<std::uint32_t>(length);
  for (int shift = 24; shift >= 0; shift -= 8) {
    out.push_back(static_cast<char>((n >> shift) & 0xFF));
  }
}

std::size_t read_stream_prefix(std::string_view bytes) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < kStreamPrefixBytes; ++i) {
    n = (n << 8) | static_cast<std::uint8_t>(bytes[i]);
  }
  return n;
}

std::string encode_for_stream(const Frame& frame, const Limits& limits) {
  std::string body = encode(frame, limits);
  std::string out;
  out.reserve(kStreamPrefixBytes + body.size());
  append_stream_prefix(out, body.size());  // <= max_frame_bytes
  out += body;
  return out;
}

std::vector<Frame> StreamDecoder::feed(std::string_view bytes) {
  // Without a partial frame waiting, frames are cut straight from `bytes`; only the tail that is
  // not yet a whole frame is copied.
  std::string_view rest = bytes;
  if (!buffer_.empty()) {
    buffer_.append(bytes);
    rest = buffer_;
  }
  std::vector<Frame> frames;
  std::size_t used = 0;
  while (rest.size() - used >= kStreamPrefixBytes) {
    std::size_t length = read_stream_prefix(rest.substr(used));
    if (length > limits_.max_frame_bytes) {
      buffer_.clear();
      throw DecodeError("a frame of " + std::to_string(length) +
                        " bytes announced, over the limit of " +
                        std::to_string(limits_.max_frame_bytes));
    }
    if (rest.size() - used - kStreamPrefixBytes < length) {
      break;
    }
    frames.push_back(decode(rest.substr(used + kStreamPrefixBytes, length), limits_));
    used += kStreamPrefixBytes + length;
  }
  if (buffer_.empty()) {
    buffer_.assign(rest.substr(used));
  } else {
    buffer_.erase(0, used);
  }
  return frames;
}

}  // namespace rapteam::wire

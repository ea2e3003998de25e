// Packing frames into MQTT payloads and back (rapteam/net/mqtt_batch.hpp).
#include <cstdint>
#include <string>
#include <utility>

#include <rapteam/net/mqtt_batch.hpp>
#include <rapteam/wire/codec.hpp>

namespace rapteam::net::mqtt {
namespace {

// A batch is the stream framing's prefixed frames one after another (wire/codec.hpp).
constexpr std::size_t kPrefixBytes = wire::kStreamPrefixBytes;

}  // namespace

std::vector<std::string> pack(std::vector<std::string> frames, std::size_t max_payload_bytes) {
  std::vector<std::string> out;
  // frames[first, i) are the batch being filled, `bytes` its size with the prefixes.
  std::size_t first = 0;
  std::size_t bytes = 0;
  const auto emit = [&](std::size_t end) {
    if (end - first == 1) {
      out.push_back(std::move(frames[first]));
    } else if (end > first) {
      std::string batch;
      batch.reserve(bytes);
      for (std::size_t j = first; j < end; ++j) {
        wire::append_stream_prefix(batch, frames[j].size());  // <= kLargestBatchedFrame
        batch += frames[j];
      }
      out.push_back(std::move(batch));
    }
    first = end;
    bytes = 0;
  };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::size_t size = kPrefixBytes + frames[i].size();
    if (frames[i].size() > kLargestBatchedFrame || size > max_payload_bytes) {
      emit(i);  // what came before it, then the frame alone
      bytes = size;
      emit(i + 1);
      continue;
    }
    if (bytes + size > max_payload_bytes)
      emit(i);
    bytes += size;
  }
  emit(frames.size());
  return out;
}

std::vector<wire::Frame> unpack(std::string_view payload, const wire::Limits& limits) {
  if (payload.empty() || payload.front() != '\0') {
    std::vector<wire::Frame> one;
    one.push_back(wire::decode(payload, limits));
    return one;
  }
  if (payload.size() > limits.max_frame_bytes)
    throw wire::DecodeError("a batch of " + std::to_string(payload.size()) +
                            " bytes is over the limit of " +
                            std::to_string(limits.max_frame_bytes));
  std::vector<wire::Frame> frames;
  std::size_t at = 0;
  while (at < payload.size()) {
    const std::string where = "batch frame " + std::to_string(frames.size() + 1) + ": ";
    const std::size_t left = payload.size() - at;
    if (left < kPrefixBytes)
      throw wire::DecodeError(where + "a length cut short (" + std::to_string(left) +
                              " bytes left)");
    const std::size_t length = wire::read_stream_prefix(payload.substr(at));
    if (length > limits.max_frame_bytes)
      throw wire::DecodeError(where + "a frame of " + std::to_string(length) +
                              " bytes announced, over the limit of " +
                              std::to_string(limits.max_frame_bytes));
    if (left - kPrefixBytes < length)
      throw wire::DecodeError(where + std::to_string(length) + " bytes announced, " +
                              std::to_string(left - kPrefixBytes) + " left in the batch");
    try {
      frames.push_back(wire::decode(payload.substr(at + kPrefixBytes, length), limits));
    } catch (const wire::DecodeError& e) {
      throw wire::DecodeError(where + e.what());
    }
    at += kPrefixBytes + length;
  }
  return frames;
}

}  // namespace rapteam::net::mqtt

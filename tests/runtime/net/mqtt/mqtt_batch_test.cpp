// The payload of an MQTT inbox message (rapteam/net/mqtt_batch.hpp; interfaces/wire-format.md,
// "Framing"): one frame alone, or a batch of length-prefixed frames. No broker: bytes only.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/net/mqtt_batch.hpp>
#include <rapteam/wire/codec.hpp>

#include "mqtt_test_support.hpp"

namespace rapteam::net::mqtt_test {
namespace {

std::vector<std::string> encoded(std::uint64_t from_seq, std::uint64_t to_seq) {
  std::vector<std::string> out;
  for (std::uint64_t seq = from_seq; seq <= to_seq; ++seq)
    out.push_back(wire::encode(data_frame("alpha", "bravo", seq)));
  return out;
}

std::string with_length(const std::string& frame) {
  std::string out;
  const auto n = static_cast<std::uint32_t>(frame.size());
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((n >> shift) & 0xFF));
  return out + frame;
}

std::vector<std::uint64_t> seqs(const std::vector<wire::Frame>& frames) {
  std::vector<std::uint64_t> out;
  for (const auto& frame : frames)
    out.push_back(frame.seq);
  return out;
}

TEST(MqttBatch, ALoneFrameTravelsAsItsCborItemAlone) {
  const auto frames = encoded(1, 1);
  const auto payloads = mqtt::pack(frames, wire::Limits{}.max_frame_bytes);
  ASSERT_EQ(payloads, frames);  // what a version-1 peer that knows no batches reads
  const auto back = mqtt::unpack(payloads[0], {});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(summary(back[0]), summary(data_frame("alpha", "bravo", 1)));
}

TEST(MqttBatch, SeveralFramesTravelInOneBatchOfLengthPrefixedFramesInTheOrderSent) {
  const auto frames = encoded(1, 3);
  const auto payloads = mqtt::pack(frames, wire::Limits{}.max_frame_bytes);
  ASSERT_EQ(payloads.size(), 1u);
  EXPECT_EQ(payloads[0], with_length(frames[0]) + with_length(frames[1]) + with_length(frames[2]));
  EXPECT_EQ(payloads[0][0], '\0');  // a batch's first byte; a frame's is a CBOR map's (0xa0-0xbf)
  EXPECT_EQ(static_cast<unsigned char>(frames[0][0]) & 0xE0, 0xA0);
  EXPECT_EQ(seqs(mqtt::unpack(payloads[0], {})), (std::vector<std::uint64_t>{1, 2, 3}));
}

TEST(MqttBatch, NoPayloadIsLargerThanTheLimitAndAFrameThatFillsOneGoesAlone) {
  const auto frames = encoded(1, 7);
  const std::size_t size = frames[0].size();  // every frame here is as large as the first
  // Room for two frames with their lengths, not three.
  const std::size_t limit = 2 * (size + 4) + 1;
  const auto payloads = mqtt::pack(frames, limit);
  ASSERT_EQ(payloads.size(), 4u);
  std::vector<std::uint64_t> all;
  for (const auto& payload : payloads) {
    EXPECT_LE(payload.size(), limit);
    for (auto seq : seqs(mqtt::unpack(payload, {})))
      all.push_back(seq);
  }
  EXPECT_EQ(all, (std::vector<std::uint64_t>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(payloads[3], frames[6]);  // the last, alone: as one frame, not a batch of one

  // A frame too large for a batch with its length goes alone, between batches of the others.
  const auto tight = mqtt::pack(frames, size + 3);
  ASSERT_EQ(tight.size(), frames.size());
  EXPECT_EQ(tight, frames);
}

TEST(MqttBatch, ABatchIsTakenWholeOrNotAtAll) {
  const auto frames = encoded(1, 3);
  const std::string batch = mqtt::pack(frames, wire::Limits{}.max_frame_bytes)[0];
  const auto reason = [](const std::string& payload, const wire::Limits& limits = {}) {
    try {
      mqtt::unpack(payload, limits);
    } catch (const wire::DecodeError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(reason(batch.substr(0, batch.size() - 1)).find("batch frame 3: "), std::string::npos)
      << reason(batch.substr(0, batch.size() - 1));
  EXPECT_NE(reason(batch + std::string("\0\0", 2)).find("a length cut short"), std::string::npos);
  // The second frame's bytes damaged: its reason, located, and none of the three taken.
  std::string damaged = batch;
  damaged[4 + frames[0].size() + 4] = '\x01';
  EXPECT_NE(reason(damaged).find("batch frame 2: "), std::string::npos) << reason(damaged);
  // A length over the frame limit, and a batch over it.
  EXPECT_NE(reason(std::string("\0\x20\0\0", 4)).find("over the limit"), std::string::npos);
  wire::Limits small;
  small.max_frame_bytes = batch.size() - 1;
  EXPECT_NE(reason(batch, small).find("a batch of"), std::string::npos) << reason(batch, small);
  EXPECT_EQ(reason(batch), "accepted");
}

}  // namespace
}  // namespace rapteam::net::mqtt_test

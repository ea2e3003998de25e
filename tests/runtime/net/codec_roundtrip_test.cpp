// Every frame kind and every message type survives encode then decode unchanged, over thousands
// of random frames from a seeded generator (random_frames.hpp): the property the wire format
// promises (interfaces/wire-format.md).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <rapteam/wire/codec.hpp>

#include "random_frames.hpp"

namespace rapteam::wire {
namespace {

constexpr int kCasesPerShape = 300;  // x (4 kinds + 10 message types) = 4,200 frames

void expect_round_trip(const Frame& frame, int seed) {
  std::string bytes = encode(frame);
  Frame back = decode(bytes);
  EXPECT_TRUE(back == frame) << "seed " << seed << ", kind " << to_string(frame.kind);
  // The encoding is a function of the frame: re-encoding gives the same bytes.
  EXPECT_EQ(encode(back), bytes) << "seed " << seed;
}

TEST(WireRoundTrip, EveryMessageTypeSurvivesEncodeThenDecode) {
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    for (int i = 0; i < kCasesPerShape; ++i) {
      int seed = static_cast<int>(t) * 100000 + i;
      testing::RandomFrames random(static_cast<std::uint64_t>(seed));
      expect_round_trip(random.frame(FrameKind::Data, static_cast<MessageType>(t)), seed);
      if (HasFailure()) {
        return;  // one seed to replay is enough
      }
    }
  }
}

TEST(WireRoundTrip, EveryFrameKindSurvivesEncodeThenDecode) {
  for (FrameKind kind : {FrameKind::Hello, FrameKind::Ack, FrameKind::Heartbeat, FrameKind::Bye}) {
    for (int i = 0; i < kCasesPerShape; ++i) {
      int seed = 7'000'000 + static_cast<int>(kind) * 1000 + i;
      testing::RandomFrames random(static_cast<std::uint64_t>(seed));
      expect_round_trip(random.frame(kind), seed);
      if (HasFailure()) {
        return;
      }
    }
  }
}

TEST(WireRoundTrip, ARealWithoutAFractionStaysAReal) {
  Frame f;
  f.kind = FrameKind::Data;
  f.from = "chief";
  f.to = "brigade-1";
  f.seq = 1;
  CapabilityReport report;
  report.rap = "chief";
  report.state = {{"water", 1.0}, {"floor", std::int64_t{1}}};
  f.message = Message{"chief", "brigade-1", msg::CapabilityInfo{report}};
  Frame back = decode(encode(f));
  const auto& state = std::get<msg::CapabilityInfo>(back.message->body).report.state;
  EXPECT_TRUE(std::holds_alternative<double>(state[0].value));
  EXPECT_TRUE(std::holds_alternative<std::int64_t>(state[1].value));
}

TEST(WireRoundTrip, NotANumberTravelsAsNotANumber) {
  Frame f;
  f.kind = FrameKind::Data;
  f.from = "a";
  f.to = "b";
  f.seq = 1;
  f.message = Message{"a", "b", msg::RoleProgress{"p", "r", "a", std::nan(""), false}};
  Frame back = decode(encode(f));
  EXPECT_TRUE(std::isnan(std::get<msg::RoleProgress>(back.message->body).progress));
}

TEST(WireRoundTrip, TheStreamFramingCarriesEveryKindInOrder) {
  testing::RandomFrames random(42);
  std::vector<Frame> sent;
  std::string stream;
  for (int i = 0; i < 50; ++i) {
    FrameKind kind = static_cast<FrameKind>(random.below(5));
    sent.push_back(random.frame(kind, static_cast<MessageType>(random.below(kMessageTypeCount))));
    stream += encode_for_stream(sent.back());
  }
  // Fed in uneven pieces (1 to 97 bytes), as a socket delivers them.
  StreamDecoder decoder;
  std::vector<Frame> received;
  for (std::size_t at = 0; at < stream.size();) {
    std::size_t n = std::min<std::size_t>(1 + random.below(97), stream.size() - at);
    for (Frame& f : decoder.feed(std::string_view(stream).substr(at, n))) {
      received.push_back(std::move(f));
    }
    at += n;
  }
  EXPECT_EQ(decoder.buffered(), 0u);
  ASSERT_EQ(received.size(), sent.size());
  for (std::size_t i = 0; i < sent.size(); ++i) {
    EXPECT_TRUE(received[i] == sent[i]) << "frame " << i;
  }
}

}  // namespace
}  // namespace rapteam::wire

// What a decoder refuses, and that it says why (interfaces/wire-format.md, "What a receiver
// does"): another version, an unknown kind or message type, a missing, unknown or mistyped field,
// anything over a limit, bytes that are not one CBOR item, a truncated stream.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <rapteam/wire/codec.hpp>

namespace rapteam::wire {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

Frame role_accepted() {
  Frame f;
  f.kind = FrameKind::Data;
  f.from = "brigade-1";
  f.to = "chief";
  f.incarnation = 7;
  f.seq = 3;
  f.ack = 2;
  f.message = Message{"brigade-1", "chief",
                      msg::RoleAccepted{"Fight Fire[location=b3]",
                                        "Primary",
                                        "brigade-1",
                                        TimePoint(Duration(1500000)),
                                        {"chief"}}};
  return f;
}

json document(const Frame& f) {
  return json::from_cbor(encode(f));
}

std::string cbor(const json& doc) {
  std::string out;
  json::to_cbor(doc, out);
  return out;
}

// The reason decode gives for `bytes`; fails the test if they decode.
std::string reason(std::string_view bytes, const Limits& limits = {}) {
  try {
    decode(bytes, limits);
  } catch (const DecodeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "decoded";
  return "";
}

TEST(WireRejection, AnotherVersionIsRefusedNamingBothVersions) {
  json doc = document(role_accepted());
  doc["version"] = 2;
  doc["new-field-of-version-2"] = true;  // the version is the reason, not this field
  EXPECT_EQ(reason(cbor(doc)), "unsupported wire version 2 (this build speaks version 1)");
}

TEST(WireRejection, AFrameWithoutAVersionIsRefused) {
  json doc = document(role_accepted());
  doc.erase("version");
  EXPECT_THAT(reason(cbor(doc)), HasSubstr("the required field \"version\" is missing"));
}

TEST(WireRejection, AnUnknownFrameKindIsRefusedWithTheLikelyIntendedOne) {
  json doc = document(role_accepted());
  doc["kind"] = "hearbeat";
  EXPECT_EQ(reason(cbor(doc)),
            "kind: unknown frame kind \"hearbeat\"; did you mean \"heartbeat\"?");
}

TEST(WireRejection, AnUnknownMessageTypeIsRefused) {
  json doc = document(role_accepted());
  doc["message"]["type"] = "role-stolen";
  EXPECT_THAT(reason(cbor(doc)), HasSubstr("message.type: unknown message type \"role-stolen\""));
}

TEST(WireRejection, AMissingFieldIsRefusedByItsPath) {
  json doc = document(role_accepted());
  doc["message"].erase("holder");
  EXPECT_EQ(reason(cbor(doc)), "message: the required field \"holder\" is missing");
}

TEST(WireRejection, AMissingNestedFieldIsRefusedByItsPath) {
  Frame f = role_accepted();
  f.message->body = msg::RoleAssigned{PlanDescriptor{"P", "P", {}, "", {}, {}}, "Primary", "chief"};
  json doc = document(f);
  doc["message"]["plan"].erase("started_at");
  EXPECT_EQ(reason(cbor(doc)), "message.plan: the required field \"started_at\" is missing");
}

TEST(WireRejection, AMistypedFieldIsRefusedSayingWhatWasExpected) {
  json doc = document(role_accepted());
  doc["message"]["told"][0] = 5;
  EXPECT_EQ(reason(cbor(doc)), "message.told[0]: expected text, found an integer");
}

TEST(WireRejection, AnUnknownFieldIsRefusedWithTheLikelyIntendedOne) {
  json doc = document(role_accepted());
  doc["message"]["holdr"] = "x";
  EXPECT_EQ(reason(cbor(doc)), "message: unknown field \"holdr\"; did you mean \"holder\"?");
}

TEST(WireRejection, AnUnknownTerminationIsRefused) {
  Frame f = role_accepted();
  f.message->body = msg::PlanEnded{"P", Termination::Achieved, {}, {}};
  json doc = document(f);
  doc["message"]["how"] = "done";
  EXPECT_THAT(reason(cbor(doc)), HasSubstr("message.how: unknown termination \"done\""));
}

TEST(WireRejection, AnIntegerOutOfItsFieldsRangeIsRefused) {
  Frame f = role_accepted();
  f.message->body = msg::AllocationPass{PlanDescriptor{"P", "P", {}, "", {}, {}}, "r", 1, {}, 0};
  json doc = document(f);
  doc["message"]["level"] = std::uint64_t{1} << 32;
  EXPECT_THAT(reason(cbor(doc)), HasSubstr("message.level: 4294967296 is over the largest value"));
  doc["message"]["level"] = -1;
  EXPECT_THAT(reason(cbor(doc)), HasSubstr("message.level: expected an unsigned integer"));
}

TEST(WireRejection, ADataFrameWithoutAMessageOrNumberIsRefused) {
  json doc = document(role_accepted());
  doc.erase("message");
  EXPECT_EQ(reason(cbor(doc)), "a data frame without a message");
  doc = document(role_accepted());
  doc["seq"] = 0;
  EXPECT_THAT(reason(cbor(doc)), HasSubstr("a data frame numbered 0"));
}

TEST(WireRejection, AFrameOverTheSizeLimitIsRefusedBeforeItIsParsed) {
  Limits limits;
  limits.max_frame_bytes = 64;
  std::string bytes = encode(role_accepted());
  ASSERT_GT(bytes.size(), 64u);
  EXPECT_EQ(reason(bytes, limits),
            "a frame of " + std::to_string(bytes.size()) + " bytes is over the limit of 64");
}

TEST(WireRejection, AStringOverTheLimitIsRefused) {
  Limits limits;
  limits.max_string_bytes = 8;
  EXPECT_EQ(reason(encode(role_accepted()), limits),
            "a string of 9 bytes is over the limit of 8");  // "brigade-1"
}

TEST(WireRejection, AMapKeyOverTheStringLimitIsRefused) {
  Limits limits;
  limits.max_string_bytes = 12;  // "incarnation" fits; the message's first key does not
  json doc = document(role_accepted());
  doc["message"]["holder"] = "x";
  doc["from"] = "x";
  doc["message"]["a-key-of-20-bytes..."] = 1;
  EXPECT_THAT(reason(cbor(doc), limits),
              HasSubstr("a map key of 20 bytes is over the limit of 12"));
}

TEST(WireRejection, AnArrayOverTheItemLimitIsRefusedFromItsDeclaredLength) {
  Limits limits;
  limits.max_items = 10;
  Frame f = role_accepted();
  std::get<msg::RoleAccepted>(f.message->body).told.assign(11, "x");
  EXPECT_EQ(reason(encode(f), limits), "an array of 11 items is over the limit of 10");
  // An array that announces 2^32 items in a few bytes is refused at once, not read.
  std::string huge("\x9b\x00\x00\x00\x01\x00\x00\x00\x00", 9);
  EXPECT_THAT(reason(huge), HasSubstr("an array of 4294967296 items is over the limit"));
}

TEST(WireRejection, AnIndefiniteArrayOverTheItemLimitIsRefusedAsItGrows) {
  Limits limits;
  limits.max_items = 3;
  std::string bytes = "\x9f\x01\x02\x03\x04\xff";  // [_ 1, 2, 3, 4]
  EXPECT_EQ(reason(bytes, limits), "a container of more than 3 items (the limit)");
}

TEST(WireRejection, NestingOverTheDepthLimitIsRefused) {
  std::string deep(17, '\x81');  // [[[[...0...]]]]: 17 arrays
  deep += '\x00';
  EXPECT_EQ(reason(deep), "nesting deeper than 16 (the limit)");
  // Even a million levels are refused at the 17th, without recursing into the rest.
  std::string deeper(1'000'000, '\x81');
  EXPECT_EQ(reason(deeper), "nesting deeper than 16 (the limit)");
}

TEST(WireRejection, EveryMessageFitsTheDefaultDepthLimit) {
  // The deepest path of the format, message.evidence[i].belief.fields[j][k], is 7 levels.
  Limits limits;
  limits.max_depth = 7;
  Frame f = role_accepted();
  Belief b("Fire", "b3");
  b.set("extinguished", true);
  f.message->body = msg::PlanEnded{"P", Termination::Achieved, {}, {Evidence{b, {}}}};
  EXPECT_NO_THROW(decode(encode(f, limits), limits));
  limits.max_depth = 6;
  EXPECT_THROW(encode(f, limits), DecodeError);
}

TEST(WireRejection, BytesThatAreNotOneCborItemAreRefused) {
  EXPECT_EQ(reason(""), "an empty frame");
  EXPECT_THAT(reason("{\"version\":1}"), HasSubstr("not CBOR"));  // JSON is not the encoding
  std::string bytes = encode(role_accepted());
  EXPECT_THAT(reason(bytes + '\x00'), HasSubstr("not CBOR"));  // a second item after the frame
  EXPECT_THAT(reason(bytes.substr(0, bytes.size() - 1)), HasSubstr("not CBOR"));  // truncated
  EXPECT_THAT(reason("\x42\x01\x02"), HasSubstr("a byte string"));
}

TEST(WireRejection, AFrameThatIsNotAMapIsRefused) {
  EXPECT_EQ(reason(cbor(json::array({1, 2}))), "frame: expected a map, found an array");
}

TEST(WireRejection, ADuplicateMapKeyIsRefused) {
  // {"version": 1, "version": 1}
  std::string bytes = "\xa2\x67version\x01\x67version\x01";
  EXPECT_EQ(reason(bytes), "the map key \"version\" twice");
}

TEST(WireRejection, TheEncoderRefusesWhatADecoderWouldRefuse) {
  Limits limits;
  limits.max_string_bytes = 4;
  EXPECT_THROW(encode(role_accepted(), limits), DecodeError);
  Frame f = role_accepted();
  f.message->from = "someone-else";
  EXPECT_THROW(encode(f), DecodeError);
  f = role_accepted();
  f.kind = FrameKind::Ack;
  EXPECT_THROW(encode(f), DecodeError);  // an ack with a message
}

TEST(StreamDecoder, ALengthOverTheLimitIsRefusedBeforeItsBytesArrive) {
  StreamDecoder decoder;
  try {
    decoder.feed(std::string("\x01\x00\x00\x01", 4));  // 16 MiB + 1 announced, nothing sent
    FAIL() << "accepted";
  } catch (const DecodeError& e) {
    EXPECT_STREQ(e.what(), "a frame of 16777217 bytes announced, over the limit of 1048576");
  }
  EXPECT_EQ(decoder.buffered(), 0u);
}

TEST(StreamDecoder, ATruncatedStreamGivesNoFrameAndKeepsWhatArrived) {
  std::string stream = encode_for_stream(role_accepted());
  StreamDecoder decoder;
  EXPECT_TRUE(decoder.feed(std::string_view(stream).substr(0, stream.size() - 1)).empty());
  EXPECT_EQ(decoder.buffered(), stream.size() - 1);
  EXPECT_EQ(decoder.feed(std::string_view(stream).substr(stream.size() - 1)).size(), 1u);
  EXPECT_EQ(decoder.buffered(), 0u);
}

TEST(StreamDecoder, AFrameThatDoesNotDecodeIsRefusedWithItsReason) {
  std::string bad = cbor(json{{"version", 9}});
  std::string stream = std::string("\x00\x00\x00", 3) + static_cast<char>(bad.size()) + bad;
  StreamDecoder decoder;
  EXPECT_THROW(
      {
        try {
          decoder.feed(stream);
        } catch (const DecodeError& e) {
          EXPECT_THAT(e.what(), HasSubstr("unsupported wire version 9"));
          throw;
        }
      },
      DecodeError);
}

TEST(StreamDecoder, AnEmptyFrameOnTheStreamIsRefused) {
  StreamDecoder decoder;
  EXPECT_THROW(decoder.feed(std::string("\x00\x00\x00\x00", 4)), DecodeError);
}

}  // namespace
}  // namespace rapteam::wire

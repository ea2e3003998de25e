// Fuzz target for the wire decoder (interfaces/wire-format.md): any bytes, as one frame and as a
// stream. It checks more than "no crash": bytes either decode or throw DecodeError (nothing else
// escapes), and a frame that decodes re-encodes to bytes that decode to the same encoding again.
// The first input byte also cuts the stream into pieces of that size, so StreamDecoder's
// buffering is explored with the decoder.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include <rapteam/wire/codec.hpp>

namespace {

void check_round_trip(const rapteam::wire::Frame& frame) {
  std::string again = rapteam::wire::encode(frame);
  if (rapteam::wire::encode(rapteam::wire::decode(again)) != again) {
    std::abort();  // the codec is not a function of the frame
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rapteam::wire;
  std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    check_round_trip(decode(bytes));
  } catch (const DecodeError&) {
  }
  if (!bytes.empty()) {
    std::size_t piece = 1 + static_cast<std::uint8_t>(bytes[0]);
    StreamDecoder stream;
    try {
      for (std::size_t at = 0; at < bytes.size(); at += piece) {
        for (const Frame& frame : stream.feed(bytes.substr(at, piece))) {
          check_round_trip(frame);
        }
      }
    } catch (const DecodeError&) {
    }
  }
  return 0;
}

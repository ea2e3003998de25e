// Placeholder until the codec lands (issue 12, item 2): every call refuses.
#include <rapteam/wire/codec.hpp>

namespace rapteam::wire {

std::string encode(const Frame&, const Limits&) {
  throw DecodeError("wire codec not built yet");
}
Frame decode(std::string_view, const Limits&) {
  throw DecodeError("wire codec not built yet");
}
std::string encode_for_stream(const Frame&, const Limits&) {
  throw DecodeError("wire codec not built yet");
}
std::vector<Frame> StreamDecoder::feed(std::string_view) {
  throw DecodeError("wire codec not built yet");
}

}  // namespace rapteam::wire

// Bytes to a JSON document (nlohmann's CBOR reader), enforcing wire::Limits as the parser goes:
// a SAX handler counts depth, items and string sizes and stops the parse at the first one over its
// limit, before the container or string is stored. (A parse callback, which builds every value
// before it is asked, measured 18x slower.)
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include <rapteam/wire/frame.hpp>

namespace rapteam::wire::detail {

/// The CBOR data item in `bytes` as a document, or DecodeError with the reason (over a limit, not
/// CBOR, a byte string or tag, a duplicate map key, bytes after the item).
nlohmann::json parse_limited(std::string_view bytes, const Limits& limits);

/// Throws DecodeError if `doc` breaks a limit a decoder enforces (for the encoder, so that it never
/// sends what a receiver must refuse).
void check_limits(const nlohmann::json& doc, const Limits& limits);

}  // namespace rapteam::wire::detail

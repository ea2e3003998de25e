// The one JSON reader of the components that take JSON input (`rapteam sdv`, `rapteam frame`):
// nlohmann-json, with what it lets through checked. A key written twice in one object is an
// error naming the key (nlohmann keeps the last silently), and a NUL byte is reported as a NUL
// at its line and column (nlohmann takes it for the end of the input).
#pragma once

#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

namespace rapteam::json {

/// Malformed JSON; what() says what and where, without nlohmann's "[json.exception...]" prefix.
class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses one JSON document. Throws ReadError.
nlohmann::json read(std::string_view text);

}  // namespace rapteam::json

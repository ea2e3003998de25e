// One line of the RAP protocol to a JSON object, enforcing the protocol's limits as nlohmann's
// parser goes (a SAX handler refuses a container or string over its limit when it meets it).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace rapteam::net::remote {

/// interfaces/rap-protocol.md, "Limits".
struct LineLimits {
  std::size_t max_line_bytes = 65536;  ///< without the '\n'
  std::size_t max_depth = 8;
  std::size_t max_items = 4096;
  std::size_t max_string_bytes = 4096;
};

/// The object on `line` (without its '\n'), or nullopt with `why` set when the line is malformed:
/// not JSON, not an object, a duplicate key, or over a limit.
std::optional<nlohmann::json> parse_line(std::string_view line, const LineLimits& limits,
                                         std::string& why);

}  // namespace rapteam::net::remote

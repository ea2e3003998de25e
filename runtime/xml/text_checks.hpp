// Private to runtime/xml: what is checked on a document's bytes before Xerces reads them, because
// Xerces says it badly or not at all. rapteam's documents are UTF-8: an encoding declaration
// naming anything else is refused where it is written (Xerces reads the bytes as UTF-8 whatever
// a 16-bit declaration says, and so loads a file the declaration misdescribes), and the first
// byte that is not UTF-8 is reported where it is (Xerces says only that a sequence is bad, at the
// last place it reported an event from).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rapteam::xml::detail {

struct TextProblem {
  std::size_t offset = 0;  ///< the byte the message is about
  std::string message;
};

/// The encoding named by the XML declaration at the start of `text`, if any, unless it is UTF-8
/// or US-ASCII: a problem at the name's first byte.
std::optional<TextProblem> check_encoding_declaration(std::string_view text);

/// The first byte that does not belong to a well-formed UTF-8 character (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF).
std::optional<TextProblem> first_invalid_utf8(std::string_view text);

}  // namespace rapteam::xml::detail

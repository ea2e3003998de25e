#include "text_checks.hpp"

#include <algorithm>
#include <cctype>
#include <regex>

#include <fmt/format.h>

namespace rapteam::xml::detail {

std::optional<TextProblem> check_encoding_declaration(std::string_view text) {
  // The declaration is the document's first bytes (after a byte-order mark) and ends at "?>";
  // reading only that far keeps the check linear and small.
  std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  if (text.compare(start, 5, "<?xml") != 0) {
    return std::nullopt;
  }
  const std::size_t end = text.find("?>", start);
  const std::string declaration(text.substr(start, end == std::string_view::npos
                                                       ? std::min<std::size_t>(text.size(), 512)
                                                       : end - start));
  static const std::regex encoding(R"([ \t\r\n]encoding[ \t\r\n]*=[ \t\r\n]*(["'])([^"']*)\1)");
  std::smatch m;
  if (!std::regex_search(declaration, m, encoding)) {
    return std::nullopt;
  }
  std::string name = m[2].str();
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (upper == "UTF-8" || upper == "US-ASCII" || upper == "ASCII") {
    return std::nullopt;
  }
  return TextProblem{start + static_cast<std::size_t>(m.position(2)),
                     fmt::format("the document declares encoding \"{}\", but rapteam reads "
                                 "documents as UTF-8 only; save it as UTF-8 and declare "
                                 "encoding=\"UTF-8\" (or leave the encoding out)",
                                 name)};
}

std::optional<TextProblem> first_invalid_utf8(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char b = byte(i);
    if (b < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    unsigned char low = 0x80;  // the range the second byte must be in (RFC 3629, section 4)
    unsigned char high = 0xBF;
    if (b >= 0xC2 && b <= 0xDF) {
      length = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      length = 3;
      low = b == 0xE0 ? 0xA0 : 0x80;   // no overlong forms
      high = b == 0xED ? 0x9F : 0xBF;  // no UTF-16 surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      length = 4;
      low = b == 0xF0 ? 0x90 : 0x80;
      high = b == 0xF4 ? 0x8F : 0xBF;  // nothing above U+10FFFF
    } else {
      return TextProblem{i, fmt::format("byte 0x{:02X} is not UTF-8 (it cannot start a "
                                        "character); rapteam reads documents as UTF-8",
                                        b)};
    }
    for (std::size_t k = 1; k < length; ++k) {
      if (i + k >= text.size()) {
        return TextProblem{i, fmt::format("the file ends inside a UTF-8 character (byte 0x{:02X} "
                                          "starts one of {} bytes)",
                                          b, length)};
      }
      const unsigned char c = byte(i + k);
      const unsigned char lo = k == 1 ? low : 0x80;
      const unsigned char hi = k == 1 ? high : 0xBF;
      if (c < lo || c > hi) {
        return TextProblem{i, fmt::format("invalid UTF-8: byte 0x{:02X} starts a character of "
                                          "{} bytes, but byte {} of it is 0x{:02X}; rapteam "
                                          "reads documents as UTF-8",
                                          b, length, k + 1, c)};
      }
    }
    i += length;
  }
  return std::nullopt;
}

}  // namespace rapteam::xml::detail

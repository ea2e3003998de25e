// Parsing XML documents with Xerces-C into an element tree, validating them against a Schema and
// reporting every problem as a Diagnostic ("FILE:LINE:COL: error: MESSAGE") in words a plan author
// can act on. Safe on any input: size, nesting and element count are bounded; DOCTYPE declarations
// (and with them entity expansion and external entities) are refused; nothing is fetched from a
// path or the network. Thread-safe: each call uses its own parser.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/xml/document.hpp>
#include <rapteam/xml/schema.hpp>

namespace rapteam::xml {

using rapteam::Diagnostic;
using rapteam::Loaded;

/// Bounds that keep a hostile or mistaken file from exhausting memory or time. Exceeding one is an
/// ordinary error at the place it happens (file:1:1 for the size).
struct Limits {
  std::size_t max_bytes = std::size_t{4} << 20;  ///< 4 MiB: far above any hand-written plan
  std::size_t max_depth = 64;                    ///< element nesting
  std::size_t max_elements = 200'000;
  std::size_t max_errors = 50;  ///< stop reporting (and parsing) after this many
};

struct ParseOptions {
  /// Validate against this schema; nullptr checks well-formedness only. Must outlive the call.
  const Schema* schema = nullptr;
  Limits limits;
};

/// Parses `text`; `file_name` names it in diagnostics. Returns the tree, or every error found.
Loaded<Document> parse_text(std::string_view text, std::string_view file_name,
                            const ParseOptions& options = {});

/// Reads and parses a file (refusing it unread if it is larger than options.limits.max_bytes). The
/// path as given names the file in diagnostics.
Loaded<Document> parse_file(const std::filesystem::path& file, const ParseOptions& options = {});

/// The root element of a document: its name and where it starts.
struct RootElement {
  std::string name;
  SourceLocation where;
};

/// The root element's name, from a parse (without validating) that stops at the end of the root's
/// start tag, however far into the file that is (up to Limits::max_bytes); nullopt if the file
/// cannot be read or does not start like an XML document. For telling document kinds apart.
std::optional<RootElement> peek_root_element(const std::filesystem::path& file);

}  // namespace rapteam::xml

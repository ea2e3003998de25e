// Private to runtime/xml: the SAX2 handler that builds the element tree while Xerces parses, keeps
// the start position of every element and attribute, and records each Xerces error with the
// element it belongs to, for explain.cpp to put into words.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <xercesc/sax2/DefaultHandler.hpp>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/xml/document.hpp>
#include <rapteam/xml/parser.hpp>

#include "schema_rules.hpp"
#include "text_cursor.hpp"

namespace rapteam::xml::detail {

inline constexpr std::size_t kNoNode = std::numeric_limits<std::size_t>::max();

/// An element as parsed, in a flat table (index order is document order).
struct Node {
  std::string name;  ///< qualified, as written
  std::string local_name;
  std::string uri;
  std::size_t parent = kNoNode;
  std::vector<std::size_t> children;
  std::vector<Attribute> attributes;
  TextPosition start;                                  ///< the '<' of the start tag
  std::uint64_t tag_end_line = 0, tag_end_column = 0;  ///< Xerces' locator after the start tag
  std::string text;
  const ElementRule* rule = nullptr;  ///< its declaration, if the schema has one for it
};

/// Where Xerces reported an error, relative to the elements around it.
enum class ErrorPlace {
  StartTag,  ///< while reading `node`'s start tag: its name or attributes
  EndTag,    ///< at `node`'s end: its content
  Other      ///< elsewhere; `node` is the innermost open element (or kNoNode)
};

struct RawError {
  std::string message;
  bool fatal = false;
  ErrorPlace place = ErrorPlace::Other;
  std::size_t node = kNoNode;
  std::uint64_t line = 0, column = 0;  ///< as Xerces reported them
  TextPosition at;                     ///< the same place, with its offset
  TextPosition bracket;                ///< the last '<' before it
  bool after_root = false;             ///< the root element had already ended
  bool at_end = false;                 ///< nothing but blanks follows it: the file ended early
  /// The source text between the previous parse event and the error, from its first non-blank
  /// character: for character data Xerces rejects (and does not report as characters).
  std::optional<TextPosition> text_start;
  std::string text;
};

/// Thrown from a handler to stop the parse (a limit was reached, a DOCTYPE seen).
struct StopParsing {};

class TreeBuilder : public xercesc::DefaultHandler {
 public:
  TreeBuilder(std::string_view text, std::string file, const Limits& limits,
              const Schema::Impl* schema);

  /// Stop as soon as the root element's start tag has been read (to tell document kinds apart).
  bool stop_at_root = false;

  std::vector<Node> nodes;
  std::vector<RawError> errors;
  /// Errors the builder found itself (limits, DOCTYPE), already in words.
  std::vector<rapteam::Diagnostic> own_errors;

  rapteam::SourceLocation location(const TextPosition& p) const;
  /// The document's text, as parsed.
  std::string_view text() const { return text_; }
  /// The position where the parse stopped.
  const TextPosition& position() const { return cursor_.position(); }

  void setDocumentLocator(const xercesc::Locator* locator) override { locator_ = locator; }
  void startElement(const XMLCh* uri, const XMLCh* local_name, const XMLCh* qname,
                    const xercesc::Attributes& attributes) override;
  void endElement(const XMLCh* uri, const XMLCh* local_name, const XMLCh* qname) override;
  void characters(const XMLCh* chars, XMLSize_t length) override;
  void processingInstruction(const XMLCh* target, const XMLCh* data) override;
  void comment(const XMLCh* chars, XMLSize_t length) override;
  void startCDATA() override;
  void endCDATA() override;
  void startDTD(const XMLCh* name, const XMLCh* public_id, const XMLCh* system_id) override;

  void warning(const xercesc::SAXParseException&) override {}
  void error(const xercesc::SAXParseException& e) override { record(e, false); }
  void fatalError(const xercesc::SAXParseException& e) override { record(e, true); }

 private:
  void catch_up();  ///< moves the cursor to the locator
  void record(const xercesc::SAXParseException& e, bool fatal);
  /// Gives errors reported since the last event, at this event's position, to `node`.
  void claim_pending(std::size_t node, ErrorPlace place);
  void locate_attributes(Node& node, std::size_t tag_end) const;
  /// Refuses a DOCTYPE in the prolog, before the root element that starts at `root`.
  void reject_doctype_before(const TextPosition& root);

  std::string_view text_;
  std::string file_;
  Limits limits_;
  const Schema::Impl* schema_;
  const xercesc::Locator* locator_ = nullptr;
  TextCursor cursor_;
  std::vector<std::size_t> open_;
  std::size_t pending_from_ = 0;
  bool root_done_ = false;
};

}  // namespace rapteam::xml::detail

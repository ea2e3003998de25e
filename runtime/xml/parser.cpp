#include <algorithm>
#include <fstream>
#include <memory>
#include <new>
#include <system_error>

#include <fmt/format.h>
#include <xercesc/framework/MemBufInputSource.hpp>
#include <xercesc/sax/SAXException.hpp>
#include <xercesc/sax2/SAX2XMLReader.hpp>
#include <xercesc/sax2/XMLReaderFactory.hpp>
#include <xercesc/util/OutOfMemoryException.hpp>
#include <xercesc/util/SecurityManager.hpp>
#include <xercesc/util/XMLException.hpp>
#include <xercesc/util/XMLUni.hpp>

#include <rapteam/xml/parser.hpp>

#include "explain.hpp"
#include "schema_rules.hpp"
#include "text_checks.hpp"
#include "tree_builder.hpp"
#include "xerces_platform.hpp"

namespace rapteam::xml {

namespace {

namespace x = xercesc;
using detail::TreeBuilder;

SourceLocation file_start(std::string_view file) {
  return {std::string(file), 1, 1};
}

std::string size_text(std::uintmax_t bytes) {
  if (bytes < 1024 * 1024) {
    return fmt::format("{} bytes", bytes);
  }
  return fmt::format("{:.1f} MB", static_cast<double>(bytes) / (1024.0 * 1024.0));
}

Diagnostic too_large(std::string_view file, std::uintmax_t size, std::size_t limit) {
  return {file_start(file),
          fmt::format("the file is {}, more than the limit of {} for one document", size_text(size),
                      size_text(limit))};
}

// What Xerces cannot say well: an empty file, or one that is not text at all.
std::optional<Diagnostic> check_text(std::string_view text, std::string_view file) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    return Diagnostic{file_start(file), "the file is empty; expected an XML document"};
  }
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    detail::TextCursor cursor(text);
    cursor.advance_to_offset(nul);
    return Diagnostic{{std::string(file), cursor.position().line, cursor.position().column},
                      "a NUL byte: this is not a UTF-8 text file, so not an XML document"};
  }
  auto problem = detail::check_encoding_declaration(text);
  if (!problem) {
    problem = detail::first_invalid_utf8(text);
  }
  if (problem) {
    detail::TextCursor cursor(text);
    cursor.advance_to_offset(problem->offset);
    return Diagnostic{{std::string(file), cursor.position().line, cursor.position().column},
                      std::move(problem->message)};
  }
  return std::nullopt;
}

// Runs Xerces over `text` with every handler of `builder`. Returns a fault message if Xerces
// itself failed (rather than reporting a document error).
std::optional<std::string> run_xerces(std::string_view text, std::string_view file,
                                      const Schema* schema, TreeBuilder& builder) {
  detail::ensure_xerces();
  try {
    std::unique_ptr<x::SAX2XMLReader> reader(x::XMLReaderFactory::createXMLReader(
        x::XMLPlatformUtils::fgMemoryManager,
        schema == nullptr ? nullptr : schema->impl().pool.get()));
    const bool validate = schema != nullptr;
    reader->setFeature(x::XMLUni::fgSAX2CoreNameSpaces, true);
    reader->setFeature(x::XMLUni::fgSAX2CoreValidation, validate);
    reader->setFeature(x::XMLUni::fgXercesDynamic, false);
    reader->setFeature(x::XMLUni::fgXercesSchema, validate);
    reader->setFeature(x::XMLUni::fgXercesSchemaFullChecking, false);
    reader->setFeature(x::XMLUni::fgXercesIdentityConstraintChecking, validate);
    reader->setFeature(x::XMLUni::fgXercesUseCachedGrammarInParse, validate);
    reader->setFeature(x::XMLUni::fgXercesCacheGrammarFromParse, false);
    // Never fetch anything: no schema named by the document, no external DTD or entity.
    reader->setFeature(x::XMLUni::fgXercesLoadSchema, false);
    reader->setFeature(x::XMLUni::fgXercesLoadExternalDTD, false);
    reader->setFeature(x::XMLUni::fgXercesDisableDefaultEntityResolution, true);
    reader->setFeature(x::XMLUni::fgXercesSkipDTDValidation, true);
    reader->setFeature(x::XMLUni::fgXercesContinueAfterFatalError, false);
    // DOCTYPEs are refused in TreeBuilder::startDTD; the entity limit is a second line.
    x::SecurityManager security;
    security.setEntityExpansionLimit(100);
    reader->setProperty(x::XMLUni::fgXercesSecurityManager, &security);
    reader->setContentHandler(&builder);
    reader->setErrorHandler(&builder);
    reader->setLexicalHandler(&builder);
    const std::u16string id = detail::to_xml(file);
    x::MemBufInputSource source(reinterpret_cast<const XMLByte*>(text.data()), text.size(),
                                id.c_str());
    try {
      reader->parse(source);
    } catch (const detail::StopParsing&) {
      // a limit was reached or a DOCTYPE seen: the builder has said so
    }
  } catch (const x::OutOfMemoryException&) {
    return "out of memory while parsing";
  } catch (const x::XMLException& e) {
    return detail::printable(detail::to_utf8(e.getMessage()));
  } catch (const x::SAXException& e) {
    return detail::printable(detail::to_utf8(e.getMessage()));
  } catch (const std::bad_alloc&) {
    return "out of memory while parsing";
  }
  return std::nullopt;
}

Element to_element(std::vector<detail::Node>& nodes, std::size_t i, const TreeBuilder& builder) {
  detail::Node& node = nodes[i];
  Element e;
  e.name = std::move(node.name);
  e.namespace_uri = std::move(node.uri);
  e.where = builder.location(node.start);
  e.attributes = std::move(node.attributes);
  e.text = std::move(node.text);
  e.children.reserve(node.children.size());
  for (std::size_t c : node.children) {
    e.children.push_back(to_element(nodes, c, builder));
  }
  return e;
}

}  // namespace

Loaded<Document> parse_text(std::string_view text, std::string_view file_name,
                            const ParseOptions& options) {
  Loaded<Document> result;
  if (text.size() > options.limits.max_bytes) {
    result.errors.push_back(too_large(file_name, text.size(), options.limits.max_bytes));
    return result;
  }
  if (auto problem = check_text(text, file_name)) {
    result.errors.push_back(std::move(*problem));
    return result;
  }
  const Schema::Impl* schema = options.schema == nullptr ? nullptr : &options.schema->impl();
  TreeBuilder builder(text, std::string(file_name), options.limits, schema);
  if (auto fault = run_xerces(text, file_name, options.schema, builder)) {
    result.errors.push_back({builder.location(builder.position()), *fault});
    return result;
  }
  if (!builder.errors.empty() || !builder.own_errors.empty()) {
    result.errors = detail::explain(builder, schema, options.limits);
    if (!result.errors.empty()) {
      return result;
    }
  }
  if (builder.nodes.empty()) {
    result.errors.push_back({file_start(file_name), "no root element"});
    return result;
  }
  Document document;
  document.file = std::string(file_name);
  document.root = to_element(builder.nodes, 0, builder);
  result.value = std::move(document);
  return result;
}

Loaded<Document> parse_file(const std::filesystem::path& file, const ParseOptions& options) {
  Loaded<Document> result;
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    result.errors.push_back({file_start(name), "is a directory, not a file"});
    return result;
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) {
    result.errors.push_back({file_start(name), "cannot read the file: " + ec.message()});
    return result;
  }
  if (size > options.limits.max_bytes) {
    result.errors.push_back(too_large(name, size, options.limits.max_bytes));
    return result;
  }
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    result.errors.push_back({file_start(name), "cannot read the file"});
    return result;
  }
  return parse_text(text, name, options);
}

std::optional<RootElement> peek_root_element(const std::filesystem::path& file) {
  // The root's start tag may come after any amount of prolog (long comments) and may itself be
  // long (a long plan name), so the kind is read from the parse, which stops at the end of that
  // tag; the text is bounded by the parse's own size limit, as parse_file() bounds the whole
  // document (a file larger than that is refused by the loader anyway).
  const std::size_t limit = Limits{}.max_bytes;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    return std::nullopt;
  }
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  std::string text(ec ? limit : static_cast<std::size_t>(std::min<std::uintmax_t>(size, limit)),
                   '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (check_text(text, file.string())) {
    return std::nullopt;
  }
  TreeBuilder builder(text, file.string(), Limits{}, nullptr);
  builder.stop_at_root = true;
  if (run_xerces(text, file.string(), nullptr, builder) || builder.nodes.empty() ||
      !builder.own_errors.empty()) {
    return std::nullopt;
  }
  // An error before the root (a malformed prolog) means this is not a document we can read.
  for (const auto& e : builder.errors) {
    if (e.place != detail::ErrorPlace::StartTag) {
      return std::nullopt;
    }
  }
  return RootElement{builder.nodes.front().name, builder.location(builder.nodes.front().start)};
}

}  // namespace rapteam::xml

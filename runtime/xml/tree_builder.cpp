#include "tree_builder.hpp"

#include <fmt/format.h>
#include <xercesc/sax/Locator.hpp>
#include <xercesc/sax/SAXParseException.hpp>
#include <xercesc/sax2/Attributes.hpp>

#include "xerces_platform.hpp"

namespace rapteam::xml::detail {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

constexpr const char* kDoctypeRefused =
    "a DOCTYPE declaration is not allowed (rapteam documents are checked against their built-in "
    "schema; DTDs and entities are refused)";

int clamp_int(std::uint64_t v) {
  return v > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
             ? std::numeric_limits<int>::max()
             : static_cast<int>(v);
}

}  // namespace

TreeBuilder::TreeBuilder(std::string_view text, std::string file, const Limits& limits,
                         const Schema::Impl* schema)
    : text_(text), file_(std::move(file)), limits_(limits), schema_(schema), cursor_(text) {}

rapteam::SourceLocation TreeBuilder::location(const TextPosition& p) const {
  return {file_, p.line, p.column};
}

void TreeBuilder::catch_up() {
  if (locator_ != nullptr) {
    cursor_.advance_to(clamp_int(locator_->getLineNumber()),
                       clamp_int(locator_->getColumnNumber()));
  }
}

void TreeBuilder::record(const xercesc::SAXParseException& e, bool fatal) {
  RawError raw;
  raw.message = printable(to_utf8(e.getMessage()));
  raw.fatal = fatal;
  raw.line = e.getLineNumber();
  raw.column = e.getColumnNumber();
  raw.node = open_.empty() ? kNoNode : open_.back();
  raw.after_root = root_done_;
  TextCursor probe(text_, cursor_.position());
  std::size_t first = cursor_.position().offset;
  probe.advance_to(clamp_int(raw.line), clamp_int(raw.column));
  raw.at = probe.position();
  raw.bracket = probe.last_open_bracket();
  while (first < raw.at.offset && is_space(text_[first])) {
    ++first;
  }
  if (first < raw.at.offset) {
    TextCursor text_cursor(text_, cursor_.position());
    text_cursor.advance_to_offset(first);
    raw.text_start = text_cursor.position();
    raw.text = std::string(text_.substr(first, raw.at.offset - first));
  }
  std::size_t rest = raw.at.offset;
  while (rest < text_.size() && is_space(text_[rest])) {
    ++rest;
  }
  raw.at_end = rest >= text_.size();
  errors.push_back(std::move(raw));
  if (errors.size() >= limits_.max_errors) {
    throw StopParsing{};
  }
}

void TreeBuilder::claim_pending(std::size_t node, ErrorPlace place) {
  const auto line = locator_ != nullptr ? locator_->getLineNumber() : 0;
  const auto column = locator_ != nullptr ? locator_->getColumnNumber() : 0;
  for (std::size_t i = pending_from_; i < errors.size(); ++i) {
    if (errors[i].line == line && errors[i].column == column && !errors[i].fatal) {
      errors[i].place = place;
      errors[i].node = node;
    }
  }
  pending_from_ = errors.size();
}

void TreeBuilder::startElement(const XMLCh* uri, const XMLCh* local_name, const XMLCh* qname,
                               const xercesc::Attributes& attributes) {
  catch_up();
  const std::size_t index = nodes.size();
  Node node;
  node.name = to_utf8(qname);
  node.local_name = to_utf8(local_name);
  node.uri = to_utf8(uri);
  node.parent = open_.empty() ? kNoNode : open_.back();
  // Attribute values cannot hold '<', so the last one passed is this tag's.
  node.start = cursor_.last_open_bracket();
  node.tag_end_line = locator_ != nullptr ? locator_->getLineNumber() : 0;
  node.tag_end_column = locator_ != nullptr ? locator_->getColumnNumber() : 0;
  for (XMLSize_t i = 0; i < attributes.getLength(); ++i) {
    Attribute a;
    a.name = to_utf8(attributes.getQName(i));
    a.value = to_utf8(attributes.getValue(i));
    a.where = location(node.start);
    a.value_where = a.where;
    node.attributes.push_back(std::move(a));
  }
  locate_attributes(node, cursor_.position().offset);
  if (nodes.empty()) {
    reject_doctype_before(node.start);
  }
  if (schema_ != nullptr && node.uri.empty()) {
    if (node.parent == kNoNode) {
      auto it = schema_->roots.find(node.local_name);
      node.rule = it == schema_->roots.end() ? nullptr : it->second;
    } else if (const ElementRule* parent = nodes[node.parent].rule; parent != nullptr) {
      node.rule = parent->child(node.local_name);
    }
  }
  if (node.parent != kNoNode) {
    nodes[node.parent].children.push_back(index);
  }
  const TextPosition start = node.start;
  nodes.push_back(std::move(node));
  open_.push_back(index);
  claim_pending(index, ErrorPlace::StartTag);
  if (stop_at_root) {
    throw StopParsing{};
  }

  if (open_.size() > limits_.max_depth) {
    own_errors.push_back(
        {location(start), fmt::format("elements are nested more than {} deep", limits_.max_depth)});
    throw StopParsing{};
  }
  if (nodes.size() > limits_.max_elements) {
    own_errors.push_back({location(start), fmt::format("more than {} elements; a file this "
                                                       "large is not supported",
                                                       limits_.max_elements)});
    throw StopParsing{};
  }
}

void TreeBuilder::endElement(const XMLCh*, const XMLCh*, const XMLCh*) {
  catch_up();
  const std::size_t index = open_.empty() ? kNoNode : open_.back();
  claim_pending(index, ErrorPlace::EndTag);
  if (!open_.empty()) {
    open_.pop_back();
  }
  root_done_ = open_.empty();
}

void TreeBuilder::characters(const XMLCh* chars, XMLSize_t length) {
  if (!open_.empty()) {
    nodes[open_.back()].text += to_utf8(chars, length);
  }
  catch_up();
}

void TreeBuilder::processingInstruction(const XMLCh*, const XMLCh*) {
  catch_up();
}
void TreeBuilder::comment(const XMLCh*, XMLSize_t) {
  catch_up();
}
void TreeBuilder::startCDATA() {
  catch_up();
}
void TreeBuilder::endCDATA() {
  catch_up();
}

void TreeBuilder::reject_doctype_before(const TextPosition& root) {
  // Xerces reports a DOCTYPE to startDTD only when it has an internal or external subset; a bare
  // <!DOCTYPE Name> passes silently. The prolog (declaration, comments, processing instructions)
  // is short: look for one there.
  std::size_t i = 0;
  while (i < root.offset) {
    const std::string_view rest = text_.substr(i, root.offset - i);
    if (rest.substr(0, 4) == "<!--") {
      const auto end = rest.find("-->", 4);
      i += end == std::string_view::npos ? rest.size() : end + 3;
    } else if (rest.substr(0, 2) == "<?") {
      const auto end = rest.find("?>", 2);
      i += end == std::string_view::npos ? rest.size() : end + 2;
    } else if (rest.substr(0, 9) == "<!DOCTYPE") {
      TextCursor at(text_);
      at.advance_to_offset(i);
      errors.clear();  // what Xerces said about the DOCTYPE is beside the point
      own_errors.push_back({location(at.position()), kDoctypeRefused});
      throw StopParsing{};
    } else {
      ++i;
    }
  }
}

void TreeBuilder::startDTD(const XMLCh*, const XMLCh*, const XMLCh*) {
  // A DOCTYPE is where entities (and entity-expansion attacks) and external DTDs come from;
  // rapteam's documents are described by their schema and never need one.
  catch_up();
  own_errors.push_back({location(cursor_.last_open_bracket()), kDoctypeRefused});
  throw StopParsing{};
}

void TreeBuilder::locate_attributes(Node& node, std::size_t tag_end) const {
  // Walk the start tag as written: <name (attr = "value")* /?>
  std::size_t i = node.start.offset + 1;
  const std::size_t end = std::min(tag_end, text_.size());
  while (i < end && !is_space(text_[i]) && text_[i] != '>' && text_[i] != '/') {
    ++i;
  }
  TextCursor walk(text_, node.start);
  while (i < end) {
    while (i < end && is_space(text_[i])) {
      ++i;
    }
    if (i >= end || text_[i] == '>' || text_[i] == '/') {
      break;
    }
    const std::size_t name_begin = i;
    while (i < end && !is_space(text_[i]) && text_[i] != '=' && text_[i] != '>' &&
           text_[i] != '/') {
      ++i;
    }
    const std::string_view name = text_.substr(name_begin, i - name_begin);
    while (i < end && (is_space(text_[i]) || text_[i] == '=')) {
      ++i;
    }
    std::size_t value_begin = i;
    if (i < end && (text_[i] == '"' || text_[i] == '\'')) {
      const char quote = text_[i];
      value_begin = ++i;
      while (i < end && text_[i] != quote) {
        ++i;
      }
      ++i;
    }
    for (auto& a : node.attributes) {
      if (a.name == name) {
        walk.advance_to_offset(name_begin);
        a.where = location(walk.position());
        walk.advance_to_offset(value_begin);
        a.value_where = location(walk.position());
        break;
      }
    }
  }
}

}  // namespace rapteam::xml::detail

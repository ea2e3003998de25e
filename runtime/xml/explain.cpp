#include "explain.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace rapteam::xml::detail {

namespace {

using rapteam::Diagnostic;

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
  if (auto best = rapteam::did_you_mean(word, candidates)) {
    return fmt::format("; did you mean '{}'?", *best);
  }
  return {};
}

std::string quoted_snippet(const std::string& text) {
  std::string s = text;
  const auto first = s.find_first_not_of(" \t\r\n");
  s = first == std::string::npos ? std::string() : s.substr(first);
  const auto last = s.find_last_not_of(" \t\r\n");
  s = last == std::string::npos ? std::string() : s.substr(0, last + 1);
  if (s.size() > 30) {
    s = s.substr(0, 27) + "...";
  }
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') {
      c = ' ';
    }
  }
  return "'" + s + "'";
}

bool contains(const std::string& text, std::string_view what) {
  return text.find(what) != std::string::npos;
}

class Explainer {
 public:
  Explainer(const TreeBuilder& built, const Schema::Impl* schema)
      : built_(built), schema_(schema), nodes_(built.nodes) {}

  std::vector<Diagnostic> run() {
    const std::size_t n = nodes_.size();
    start_messages_.resize(n);
    end_messages_.resize(n);
    text_.assign(n, nullptr);
    reported_unknown_.assign(n, false);
    std::vector<const RawError*> other;
    for (const auto& e : built_.errors) {
      if (e.node != kNoNode && e.place == ErrorPlace::StartTag) {
        start_messages_[e.node].push_back(e.message);
      } else if (e.node != kNoNode && e.place == ErrorPlace::EndTag) {
        end_messages_[e.node].push_back(e.message);
      } else if (e.node != kNoNode && !e.fatal && contains(e.message, "character data")) {
        // Blank text is forgiven: only the first text with something in it is reported.
        if (text_[e.node] == nullptr && e.text_start) {
          text_[e.node] = &e;
        }
      } else {
        other.push_back(&e);
      }
    }
    // Without a schema there is nothing to explain element by element: only well-formedness.
    const std::size_t checked = schema_ == nullptr ? 0 : n;
    // Below an element reported as unknown, its errors say nothing new; below one a wildcard
    // admitted (no rule, nothing reported), Xerces' own words are all there is.
    enum class Skip { No, Reported, Wildcard };
    std::vector<Skip> skip(n, Skip::No);
    for (std::size_t i = 0; i < checked; ++i) {
      const Node& node = nodes_[i];
      if (node.parent != kNoNode && skip[node.parent] != Skip::No) {
        skip[i] = skip[node.parent];
        if (skip[i] == Skip::Wildcard) {
          raw_messages(i);
        }
        continue;
      }
      if (node.rule == nullptr) {
        if (!start_messages_[i].empty()) {
          unknown_element(i);
          skip[i] = Skip::Reported;
        } else {
          skip[i] = Skip::Wildcard;
          raw_messages(i);
        }
        continue;
      }
      if (!start_messages_[i].empty()) {
        start_tag(i);
      }
      if (text_[i] != nullptr) {
        text(i);
      }
      if (!end_messages_[i].empty()) {
        content(i);
      }
    }
    for (const RawError* e : other) {
      elsewhere(*e);
    }
    for (const auto& d : built_.own_errors) {
      out_.push_back(d);
    }
    rapteam::sort_diagnostics(out_);
    return std::move(out_);
  }

 private:
  void add(const TextPosition& at, std::string message) {
    out_.push_back({built_.location(at), std::move(message)});
  }
  void add(const rapteam::SourceLocation& at, std::string message) {
    out_.push_back({at, std::move(message)});
  }

  void raw_messages(std::size_t i) {
    const Node& node = nodes_[i];
    for (const auto* list : {&start_messages_[i], &end_messages_[i]}) {
      for (const auto& m : *list) {
        add(node.start, fmt::format("<{}>: {}", node.name, m));
      }
    }
    if (text_[i] != nullptr) {
      add(*text_[i]->text_start, fmt::format("text in <{}> is not valid here", node.name));
    }
  }

  void unknown_element(std::size_t i) {
    if (reported_unknown_[i]) {
      return;
    }
    reported_unknown_[i] = true;
    const Node& node = nodes_[i];
    const std::string ns =
        node.uri.empty() ? std::string() : fmt::format(" (in namespace '{}')", node.uri);
    if (node.parent == kNoNode) {
      const std::vector<std::string> roots = root_names();
      add(node.start, fmt::format("unknown root element '{}'{}; expected {}{}", node.name, ns,
                                  list_of(roots), suggestion(node.local_name, roots)));
      return;
    }
    const Node& parent = nodes_[node.parent];
    const std::vector<std::string> allowed = parent.rule->child_names();
    if (!node.uri.empty() && parent.rule->child(node.local_name) != nullptr) {
      add(node.start, fmt::format("element '{}' is in namespace '{}'; <{}> expects {}, without a "
                                  "namespace",
                                  node.name, node.uri, parent.name, node.local_name));
      return;
    }
    if (allowed.empty()) {
      add(node.start, fmt::format("unknown element '{}'{} in <{}>, which holds no elements",
                                  node.name, ns, parent.name));
      return;
    }
    add(node.start,
        fmt::format("unknown element '{}'{} in <{}>; expected {}{}", node.name, ns, parent.name,
                    list_of(allowed), suggestion(node.local_name, allowed)));
  }

  void start_tag(std::size_t i) {
    const Node& node = nodes_[i];
    const ElementRule& rule = *node.rule;
    const std::size_t before = out_.size();
    for (const Attribute& a : node.attributes) {
      if (a.name.find(':') != std::string::npos) {
        continue;  // xsi:... and other namespaced attributes are Xerces' to judge
      }
      const AttributeRule* ar = rule.attribute(a.name);
      if (ar == nullptr) {
        if (!rule.any_attribute) {
          const auto names = rule.attribute_names();
          add(a.where, names.empty()
                           ? fmt::format("unknown attribute '{}' on <{}>, which takes none", a.name,
                                         node.name)
                           : fmt::format("unknown attribute '{}' on <{}>; expected {}{}", a.name,
                                         node.name, list_of(names), suggestion(a.name, names)));
        }
        continue;
      }
      if (auto expected = schema_->check_value(*ar, a.value)) {
        std::string hint =
            ar->enumeration.empty() ? std::string() : suggestion(a.value, ar->enumeration);
        const bool blank = a.value.find_first_not_of(" \t\r\n") == std::string::npos;
        if (blank && expected->rfind("text", 0) == 0) {
          // A name pattern rejected a blank value: the pattern itself says nothing useful.
          add(a.value_where,
              fmt::format("attribute '{}' of <{}> must not be empty", a.name, node.name));
        } else if (blank) {
          add(a.value_where, fmt::format("attribute '{}' of <{}> is empty; expected {}", a.name,
                                         node.name, *expected));
        } else {
          add(a.value_where, fmt::format("attribute '{}' of <{}> must be {}; found '{}'{}", a.name,
                                         node.name, *expected, a.value, hint));
        }
      }
    }
    for (const AttributeRule& ar : rule.attributes) {
      if (!ar.required) {
        continue;
      }
      const bool present = std::any_of(node.attributes.begin(), node.attributes.end(),
                                       [&](const Attribute& a) { return a.name == ar.name; });
      if (!present) {
        add(node.start,
            fmt::format("<{}> is missing the required attribute '{}'", node.name, ar.name));
      }
    }
    if (out_.size() == before) {
      for (const auto& m : start_messages_[i]) {
        add(node.start, fmt::format("<{}>: {}", node.name, m));
      }
    }
  }

  void text(std::size_t i) {
    const Node& node = nodes_[i];
    const RawError& e = *text_[i];
    if (node.rule->text_allowed) {
      add(*e.text_start, fmt::format("text in <{}> is not valid here", node.name));
      return;
    }
    add(*e.text_start,
        fmt::format("unexpected text {} in <{}>, which holds {}", quoted_snippet(e.text), node.name,
                    node.rule->children.empty() ? "no text" : "only elements"));
  }

  void content(std::size_t i) {
    const Node& node = nodes_[i];
    const ElementRule& rule = *node.rule;
    std::vector<std::string> names;
    for (std::size_t c : node.children) {
      // A namespaced child never matches a declaration of this (namespace-less) schema.
      names.push_back(nodes_[c].uri.empty() ? nodes_[c].local_name : nodes_[c].name);
    }
    const auto failing = schema_->first_invalid_child(rule, names);
    if (!failing) {
      for (const auto& m : end_messages_[i]) {
        add(node.start, fmt::format("<{}>: {}", node.name, m));
      }
      return;
    }
    const std::vector<std::string> prefix(names.begin(),
                                          names.begin() + static_cast<std::ptrdiff_t>(*failing));
    const std::vector<std::string> allowed = schema_->allowed_after(rule, prefix);
    if (*failing == names.size()) {
      add(node.start, allowed.empty() ? fmt::format("<{}> is incomplete", node.name)
                                      : fmt::format("<{}> is incomplete: expected {}", node.name,
                                                    list_of(allowed)));
      return;
    }
    const std::size_t child = node.children[*failing];
    if (nodes_[child].rule == nullptr) {
      unknown_element(child);
      return;
    }
    const std::string expected = allowed.empty()
                                     ? fmt::format("no more elements here; <{}> ends", node.name)
                                     : list_of(allowed);
    add(nodes_[child].start, fmt::format("element <{}> is not allowed here in <{}>; expected {}",
                                         nodes_[child].name, node.name, expected));
  }

  // An attribute value whose closing quote is missing runs on to the next quote, often on a later
  // line, and Xerces complains only about what follows that quote ("whitespace expected").
  // When the error comes right after a quote whose value runs over a line end or a '<', or ends
  // in '=' (it swallowed the next attribute's name), the value that opened at the quote before
  // is the likely mistake: it is reported where it opens.
  bool unterminated_value(const RawError& e) {
    const std::string_view text = built_.text();
    const std::size_t at = e.at.offset;
    if (!e.fatal || at == 0 || at > text.size()) {
      return false;
    }
    const char quote = text[at - 1];
    if (quote != '"' && quote != '\'') {
      return false;
    }
    const std::size_t open = at >= 2 ? text.rfind(quote, at - 2) : std::string_view::npos;
    if (open == std::string_view::npos) {
      return false;
    }
    const std::string_view value = text.substr(open + 1, at - 1 - (open + 1));
    const auto last = value.find_last_not_of(" \t\r\n");
    const bool swallowed_name = last != std::string_view::npos && value[last] == '=';
    if (value.find_first_of("\n\r<") == std::string_view::npos && !swallowed_name) {
      return false;
    }
    // The attribute's name: the word before "=" before the opening quote.
    std::size_t name_end = open;
    while (name_end > 0 &&
           (text[name_end - 1] == '=' || text[name_end - 1] == ' ' || text[name_end - 1] == '\t' ||
            text[name_end - 1] == '\n' || text[name_end - 1] == '\r')) {
      --name_end;
    }
    std::size_t name_start = name_end;
    while (name_start > 0 && text[name_start - 1] != ' ' && text[name_start - 1] != '\t' &&
           text[name_start - 1] != '\n' && text[name_start - 1] != '\r' &&
           text[name_start - 1] != '<' && text[name_start - 1] != quote) {
      --name_start;
    }
    TextCursor cursor(text);
    cursor.advance_to_offset(open);
    const TextPosition opened = cursor.position();
    cursor.advance_to_offset(at - 1);
    const std::string name(text.substr(name_start, name_end - name_start));
    add(opened, fmt::format("the value of attribute '{}' opened here is not closed: its closing "
                            "{} is missing, so the value runs on to the {} at line {}, column {} "
                            "(and Xerces then reports: {})",
                            name, quote == '"' ? "'\"'" : "\"'\"", quote == '"' ? "'\"'" : "\"'\"",
                            cursor.position().line, cursor.position().column, e.message));
    return true;
  }

  void elsewhere(const RawError& e) {
    if (unterminated_value(e)) {
      return;
    }
    const Node* open = e.node == kNoNode ? nullptr : &nodes_[e.node];
    if (e.fatal && e.after_root) {
      add(e.at,
          fmt::format("unexpected content after the root element </{}>: a document has one root "
                      "element",
                      nodes_.empty() ? std::string("?") : nodes_.front().name));
      return;
    }
    if (contains(e.message, "expected end of tag") && open != nullptr) {
      add(e.bracket, fmt::format("expected </{}> to close <{}> from line {}, column {}", open->name,
                                 open->name, open->start.line, open->start.column));
      return;
    }
    if (e.fatal && (e.at_end || contains(e.message, "unexpected end of input") ||
                    contains(e.message, "unexpected end of file"))) {
      if (open != nullptr) {
        add(e.at, fmt::format("unexpected end of file: <{}> from line {}, column {} is not "
                              "closed",
                              open->name, open->start.line, open->start.column));
      } else {
        add(e.at, "unexpected end of file: the root element is not complete");
      }
      return;
    }
    if (contains(e.message, "invalid document structure") && nodes_.empty()) {
      add(e.at, "not an XML document: expected a root element ('<Name ...>')");
      return;
    }
    add(e.at, e.message);
  }

  std::vector<std::string> root_names() const {
    std::vector<std::string> names;
    if (schema_ != nullptr) {
      for (const auto& [name, rule] : schema_->roots) {
        names.push_back(name);
      }
    }
    return names;
  }

  const TreeBuilder& built_;
  const Schema::Impl* schema_;
  const std::vector<Node>& nodes_;
  std::vector<std::vector<std::string>> start_messages_;
  std::vector<std::vector<std::string>> end_messages_;
  std::vector<const RawError*> text_;
  std::vector<bool> reported_unknown_;
  std::vector<Diagnostic> out_;
};

}  // namespace

std::string list_of(const std::vector<std::string>& names) {
  if (names.empty()) {
    return "nothing";
  }
  if (names.size() == 1) {
    return names[0];
  }
  if (names.size() == 2) {
    return names[0] + " or " + names[1];
  }
  return fmt::format("one of {}", fmt::join(names, ", "));
}

std::vector<rapteam::Diagnostic> explain(const TreeBuilder& built, const Schema::Impl* schema,
                                         const Limits& limits) {
  std::vector<Diagnostic> out = Explainer(built, schema).run();
  if (built.errors.size() >= limits.max_errors && !out.empty()) {
    const auto where = out.back().where;
    out.push_back(
        {where, fmt::format("too many errors ({} or more); stopping here", limits.max_errors)});
  }
  return out;
}

}  // namespace rapteam::xml::detail

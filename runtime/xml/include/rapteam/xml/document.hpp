// The element tree the XML helper returns: element and attribute names, values and positions, with
// every position pointing at the start of what it names (the '<' of a start tag, the first letter
// of an attribute name), so that loaders built on it can report FILE:LINE:COL for any mistake.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/source_location.hpp>

namespace rapteam::xml {

using rapteam::SourceLocation;

struct Attribute {
  std::string
      name;  ///< as written, with its prefix if any ("Name", "xsi:noNamespaceSchemaLocation")
  std::string value;     ///< after XML normalisation (references expanded, schema whitespace rules)
  SourceLocation where;  ///< the first character of the attribute's name
  SourceLocation value_where;  ///< the first character of its value (after the quote)
};

struct Element {
  std::string name;                   ///< as written, with its prefix if any
  std::string namespace_uri;          ///< empty in rapteam's own documents, which have no namespace
  SourceLocation where;               ///< the '<' of its start tag
  std::vector<Attribute> attributes;  ///< in the order written; namespace declarations left out
  std::vector<Element> children;      ///< child elements, in document order
  std::string text;  ///< the character data directly inside it, concatenated (CDATA included)

  /// The attribute of that name, or nullptr.
  const Attribute* attribute(std::string_view attribute_name) const;
  /// The first child element of that name, or nullptr.
  const Element* first_child(std::string_view child_name) const;
  /// Every child element of that name, in document order.
  std::vector<const Element*> children_named(std::string_view child_name) const;
};

/// A parsed (and, if a schema was given, valid) document.
struct Document {
  std::string file;  ///< the name diagnostics use
  Element root;
};

}  // namespace rapteam::xml

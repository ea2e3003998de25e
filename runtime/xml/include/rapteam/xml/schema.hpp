// An XML Schema (XSD) compiled once and shared: the grammar Xerces-C validates documents against,
// and what the helper needs to explain a validation error in words (which elements and attributes
// are allowed where, and what values an attribute takes).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rapteam::xml {

/// The XSD text itself is broken: a programming error in the library or an embedding application,
/// never a user's mistake.
class SchemaError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// A compiled schema, immutable after construction and safe to share between threads. Schemas are
/// loaded from memory (rapteam embeds its XSDs in the library), never from a path or the network;
/// a schema must be self-contained (no xs:include or xs:import).
///
/// Only schemas without a target namespace are supported: rapteam's documents have none, so that
/// seed 003's Figure 2 loads exactly as printed.
class Schema {
 public:
  /// Compiles `xsd`; `name` (e.g. "team-plans.xsd") appears in SchemaError messages. Throws
  /// SchemaError if the XSD is invalid.
  Schema(std::string name, std::string_view xsd);
  ~Schema();
  Schema(const Schema&) = delete;
  Schema& operator=(const Schema&) = delete;

  const std::string& name() const;
  /// The elements a document may have as its root, sorted.
  std::vector<std::string> root_elements() const;

  struct Impl;
  /// For the parser (runtime/xml/): the compiled grammar and the rules derived from it.
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace rapteam::xml

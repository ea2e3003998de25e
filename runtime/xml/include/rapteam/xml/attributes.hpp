// Typed access to an element's attributes, for loaders built on the XML helper: each accessor
// returns the value or, when the attribute is missing (and required) or malformed, nothing, after
// adding a Diagnostic at the attribute (or the element) that says what was expected. A loader reads
// every attribute it needs, then checks `errors` once.
//
// These checks repeat what a schema may already have checked, on purpose: documents built without
// a schema (or with a looser one) then get the same messages, and the loader never trusts a value
// it has not converted itself.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <rapteam/core/time.hpp>
#include <rapteam/core/diagnostic.hpp>
#include <rapteam/xml/document.hpp>

namespace rapteam::xml {

using rapteam::Diagnostic;

/// Whether an attribute must be written.
enum class Need { Optional, Required };

/// An interval of real numbers, each end inclusive unless marked exclusive.
struct RealRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;

  bool contains(double v) const;
  /// "a number from 0 to 1", "a number greater than 0", "a number".
  std::string describe() const;
};

struct IntegerRange {
  std::int64_t min = std::numeric_limits<std::int64_t>::min();
  std::int64_t max = std::numeric_limits<std::int64_t>::max();
  /// "a whole number from 1 to 10", "a whole number of at least 0".
  std::string describe() const;
};

/// One allowed spelling of an enumerated attribute and the value it stands for.
template <typename E>
struct Choice {
  std::string_view text;
  E value;
};

class AttributeReader {
 public:
  /// Reads `element`'s attributes; diagnostics go to `errors` (which must outlive the reader).
  AttributeReader(const Element& element, std::vector<Diagnostic>& errors);

  /// The text as written. Required: a missing or blank value is an error.
  std::optional<std::string> string(std::string_view name, Need need = Need::Optional);
  /// A finite decimal number ("0.8", "-2", "1e3") within `range`.
  std::optional<double> real(std::string_view name, RealRange range = {},
                             Need need = Need::Optional);
  /// A whole number within `range`.
  std::optional<std::int64_t> integer(std::string_view name, IntegerRange range = {},
                                      Need need = Need::Optional);
  /// true/false (any letter case) or 1/0.
  std::optional<bool> boolean(std::string_view name, Need need = Need::Optional);
  /// A duration written in seconds (a decimal number, "1.5"), within `range` (seconds); never more
  /// than a billion seconds, so that it fits the runtime's microsecond Duration.
  std::optional<Duration> seconds(std::string_view name, RealRange range = {.min = 0},
                                  Need need = Need::Optional);
  /// One of `choices`, spelled exactly; a near miss is suggested ("did you mean 'achieved'?").
  template <typename E>
  std::optional<E> one_of(std::string_view name, std::initializer_list<Choice<E>> choices,
                          Need need = Need::Optional);

  /// Reports every attribute not read through this reader (a typo, or one this element does not
  /// take), suggesting the closest name that was read. Namespaced attributes (xsi:...) are ignored.
  void reject_unread();

  const Element& element() const { return element_; }
  /// No diagnostic was added through this reader.
  bool ok() const { return errors_.size() == errors_before_; }

 private:
  /// The attribute, marked as read; a Required one that is missing is reported.
  const Attribute* find(std::string_view name, Need need);
  void bad_value(const Attribute& attribute, std::string_view expected, std::string_view hint = {});
  std::optional<std::size_t> choice_index(std::string_view name,
                                          const std::vector<std::string_view>& texts, Need need);

  const Element& element_;
  std::vector<Diagnostic>& errors_;
  std::size_t errors_before_;
  std::set<std::string, std::less<>> read_;
};

template <typename E>
std::optional<E> AttributeReader::one_of(std::string_view name,
                                         std::initializer_list<Choice<E>> choices, Need need) {
  std::vector<std::string_view> texts;
  texts.reserve(choices.size());
  for (const auto& c : choices) {
    texts.push_back(c.text);
  }
  const auto index = choice_index(name, texts, need);
  if (!index) {
    return std::nullopt;
  }
  return (choices.begin() + *index)->value;
}

}  // namespace rapteam::xml

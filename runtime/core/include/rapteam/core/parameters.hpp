// An adapter's manifest (the roster parameters it reads: name, type, range, default, doc) and the
// one reader of a RAP's <Parameter>s that every adapter uses. The same manifest drives the reader
// (when a team is built), `rapteam validate` (before it is) and `rapteam adapters` (the listing),
// so the three can never disagree. See docs/roster.md, "Adapters and their parameters".
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/source_location.hpp>

namespace rapteam {

/// A RAP's <Parameter>s as written: name -> value.
using ParameterValues = std::map<std::string, std::string, std::less<>>;

enum class ParameterType {
  Text,     ///< any text (may_be_empty says whether "" is allowed)
  Number,   ///< a finite decimal number within [low, high] (open bounds exclude the bound)
  Integer,  ///< a whole number within [low, high]
  Words,    ///< names separated by white space
};
std::string_view to_string(ParameterType type);

/// One parameter an adapter reads.
struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::Text;
  double low = -std::numeric_limits<double>::infinity();
  bool low_open = false;  ///< true: the value must be greater than `low`
  double high = std::numeric_limits<double>::infinity();
  bool high_open = false;            ///< true: the value must be less than `high`
  std::vector<std::string> choices;  ///< when not empty, the value must be one of these
  bool may_be_empty = true;          ///< Text and Words: whether "" is accepted
  std::string default_value;         ///< what an absent parameter means, as text for people
  std::string doc;                   ///< one line: what it sets
  std::string expects;  ///< "a number of seconds greater than 0"; derived from the range if empty

  /// What a valid value is, for messages: `expects`, or a phrase made from type and range.
  [[nodiscard]] std::string expectation() const;
  /// Why `value` is not valid, or nullopt when it is: "parameter 'x' must be ...; found '...'".
  [[nodiscard]] std::optional<std::string> check(std::string_view value) const;
};

/// What an adapter registers under its name: what it is and the parameters it reads. A roster
/// parameter not listed here is a mistake.
struct AdapterManifest {
  std::string name;  ///< the roster's Adapter="..." ("sdv.crowd")
  std::string doc;   ///< one line
  std::vector<ParameterSpec> parameters;

  [[nodiscard]] const ParameterSpec* find(std::string_view parameter) const;
  [[nodiscard]] std::vector<std::string> parameter_names() const;
};

/// One mistake in a RAP's parameters: which parameter (empty for none in particular) and what.
struct ParameterProblem {
  std::string parameter;
  std::string message;  ///< "unknown parameter 'peroid'; did you mean 'period'?"
};

/// Every mistake in `values` against `manifest`, in name order: unknown names (with a
/// did-you-mean, or the list of known names when none is near), and values of the wrong type or
/// outside their range. `what` names the RAP's kind in the list of known names ("a crowd RAP").
[[nodiscard]] std::vector<ParameterProblem> check_parameters(const AdapterManifest& manifest,
                                                             const ParameterValues& values,
                                                             std::string_view what);

/// Reads one RAP's parameters through its manifest. The constructor checks them all (the first
/// mistake is thrown); the getters then only convert. Each mistake, here or in an adapter's own
/// cross-parameter checks (fail()), is a std::invalid_argument "WHERE: WHAT 'ID': MESSAGE".
class ParameterReader {
 public:
  /// `what` names the RAP's kind in messages ("crowd RAP"), `id` the RAP.
  ParameterReader(const AdapterManifest& manifest, const ParameterValues& values,
                  SourceLocation where, std::string what, std::string id);

  /// The value as written, or null when absent.
  [[nodiscard]] const std::string* text(std::string_view name) const;
  [[nodiscard]] std::string string(std::string_view name, std::string fallback) const;
  [[nodiscard]] double number(std::string_view name, double fallback) const;
  [[nodiscard]] int integer(std::string_view name, int fallback) const;
  /// A Words parameter split at white space; `fallback` when absent.
  [[nodiscard]] std::vector<std::string> words(std::string_view name,
                                               std::vector<std::string> fallback = {}) const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const ParameterSpec& spec(std::string_view name, ParameterType type) const;

  const AdapterManifest& manifest_;
  const ParameterValues& values_;
  SourceLocation where_;
  std::string what_;
  std::string id_;
};

/// `text` split at white space.
[[nodiscard]] std::vector<std::string> split_words(std::string_view text);

}  // namespace rapteam

// The model of a declarative plan-test file (docs/testing-plans.md, plans/schema/plan-tests.xsd):
// what plan_test_loader.hpp reads, plan_test_checker.hpp checks against a roster and plans, and
// plan_test_runner.hpp runs. Every name a step refers to (a RAP, a plan, a role, a message type) is
// kept as written, with where it was written, so that each mistake is reported at its attribute.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/core/source_location.hpp>
#include <rapteam/core/time.hpp>

namespace rapteam::testing {

/// An attribute's value as written and where the attribute is (its name's first character).
struct Written {
  std::string text;
  SourceLocation where;
};

/// Count="3", or Min="1" and/or Max="4": the bounds an expectation puts on a number. Count and
/// Min/Max exclude each other; at least one is written (the loader checks both).
struct CountBounds {
  std::optional<std::uint64_t> exact;
  std::optional<std::uint64_t> min;
  std::optional<std::uint64_t> max;

  bool admits(std::uint64_t n) const;
  /// "3", "1..4", "at least 1", "at most 4".
  std::string str() const;
};

/// One step of a test: something that happens or an expectation, by its element name.
struct PlanTestStep {
  std::string element;  ///< "Sense", "ExpectOffers", ...
  SourceLocation where;
  std::map<std::string, Written, std::less<>> attributes;  ///< as written
  /// <Sense> and <ReportState>: the fields, typed as docs/testing-plans.md says.
  std::vector<Field> fields;
  /// The names a step lists, each where it is written: <ExpectOrder>'s message types in the order
  /// expected, <Partition Raps="...">'s RAPs, <ExpectExactlyOne Roles="...">'s role labels.
  std::vector<Written> list;
  /// Numbers, read (and bounded) when the file is loaded.
  std::optional<Duration> seconds;  ///< Advance Seconds, Rap Delay, Link Latency
  std::optional<double> number;     ///< Progress Fraction, ReportCapability Value, Link Loss
  CountBounds count;                ///< Count/Min/Max, ExpectPlans Active

  bool is_expectation() const { return element.starts_with("Expect"); }
  const Written* attribute(std::string_view name) const;
  /// The attribute's text, or `fallback` when it is not written.
  std::string text(std::string_view name, std::string_view fallback = {}) const;
};

/// <Setup>: what the team of one test is built with (unset: the defaults).
struct PlanTestSetup {
  std::optional<Written> max_asked;  ///< checked by the loader (top::MaxAsked::parse)
  std::optional<std::uint64_t> seed;
  std::optional<Duration> latency;
  std::optional<double> loss;
  std::optional<Written> instantiation;  ///< "AnyProxy" or "SensedOnly"
  SourceLocation where;
};

struct PlanTestCase {
  Written name;
  SourceLocation where;
  PlanTestSetup setup;
  std::vector<PlanTestStep> steps;  ///< in order, the <Setup> left out
};

/// A whole <PlanTests> file: the roster and plans it names (relative to the file) and its tests.
struct PlanTestSuite {
  std::string file;  ///< as given to the loader
  Written roster;
  std::vector<Written> plans;
  std::vector<PlanTestCase> tests;
};

/// A <Field> value as written, by the one rule of plan tests and team scripts
/// (docs/testing-plans.md): Type ("bool", "integer", "real", "string") says which; without it,
/// true/false (any case) is a bool, a whole number an integer, a decimal number a real, anything
/// else a string. Empty when the text is not of the Type given.
std::optional<Value> field_value(const std::string& text, const std::string& type);

}  // namespace rapteam::testing

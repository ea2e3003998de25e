#include <algorithm>
#include <charconv>
#include <memory>

#include <fmt/format.h>

#include <rapteam/testing/plan_test_runner.hpp>
#include <rapteam/testing/team_harness.hpp>
#include <rapteam/top/loader.hpp>
#include <rapteam/xml/attributes.hpp>
#include <rapteam/xml/parser.hpp>

namespace rapteam::testing {

namespace embedded {
std::string_view plan_tests_xsd();  // generated from plans/schema/plan-tests.xsd
}  // namespace embedded

namespace {

using xml::Element;
using xml::Need;

const xml::Schema& plan_tests_schema() {
  static const xml::Schema schema("plan-tests.xsd", embedded::plan_tests_xsd());
  return schema;
}

/// A field value as written: Type says which, else true/false is a bool, a whole number an
/// integer, a decimal number a real, anything else a string.
std::optional<Value> field_value(const std::string& text, const std::string& type) {
  auto as_integer = [&]() -> std::optional<Value> {
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
      return std::nullopt;
    }
    return Value(v);
  };
  auto as_real = [&]() -> std::optional<Value> {
    double v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
      return std::nullopt;
    }
    return Value(v);
  };
  auto as_bool = [&]() -> std::optional<Value> {
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "true")
      return Value(true);
    if (lower == "false")
      return Value(false);
    return std::nullopt;
  };
  if (type == "string")
    return Value(text);
  if (type == "bool")
    return as_bool();
  if (type == "integer")
    return as_integer();
  if (type == "real")
    return as_real();
  if (auto b = as_bool())
    return b;
  if (auto i = as_integer())
    return i;
  if (auto r = as_real())
    return r;
  return Value(text);
}

// Every number a plan test writes, read through the bounded AttributeReader plans are read with: a
// malformed or oversized value ("Seed" past 2^63 - 1, Delay="1e13") is a FILE:LINE:COL error when
// the file is loaded, never an exception from std::stoull or a Duration that overflows.
std::optional<std::int64_t> count_attribute(const Element& e, std::string_view name,
                                            std::vector<Diagnostic>& errors) {
  return xml::AttributeReader(e, errors).integer(name, {.min = 0});
}
std::optional<Duration> seconds_attribute(const Element& e, std::string_view name,
                                          std::vector<Diagnostic>& errors) {
  return xml::AttributeReader(e, errors).seconds(name);
}
std::optional<double> probability_attribute(const Element& e, std::string_view name,
                                            std::vector<Diagnostic>& errors) {
  return xml::AttributeReader(e, errors).real(name, {.min = 0, .max = 1});
}

/// Checks every numeric attribute of `e` and its descendants (the names mean the same wherever
/// they appear in a plan-test file).
void check_numbers(const Element& e, std::vector<Diagnostic>& errors) {
  for (const std::string_view name : {"Seed", "Active", "Count", "Min", "Max"}) {
    (void)count_attribute(e, name, errors);
  }
  for (const std::string_view name : {"Latency", "Delay", "Seconds"}) {
    (void)seconds_attribute(e, name, errors);
  }
  (void)probability_attribute(e, "Loss", errors);
  for (const Element& child : e.children) {
    check_numbers(child, errors);
  }
}

// Readers for a test that runs: the file's numbers were checked when it was loaded.
std::optional<std::int64_t> count_of(const Element& e, std::string_view name) {
  std::vector<Diagnostic> checked_at_load;
  return count_attribute(e, name, checked_at_load);
}
std::optional<Duration> seconds_of(const Element& e, std::string_view name) {
  std::vector<Diagnostic> checked_at_load;
  return seconds_attribute(e, name, checked_at_load);
}

/// "Fight Fire[location=b3]" -> the instance as a proxy knows it, if it does.
const state::PlanInstance* find_plan(TeamHarness& team, const std::string& proxy,
                                     const std::string& id) {
  return team.proxy(proxy).plan(id);
}

std::optional<MessageType> message_type(std::string_view name) {
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    if (to_string(static_cast<MessageType>(t)) == name) {
      return static_cast<MessageType>(t);
    }
  }
  return std::nullopt;
}

std::string roles_text(const std::vector<std::string>& ids) {
  std::string text;
  for (const auto& id : ids) {
    text += (text.empty() ? "" : ", ") + id;
  }
  return text.empty() ? "none" : text;
}

class TestRun {
 public:
  TestRun(std::string file, std::shared_ptr<const top::PlanLibrary> plans,
          std::shared_ptr<const top::Roster> roster)
      : file_(std::move(file)), plans_(std::move(plans)), roster_(std::move(roster)) {}

  PlanTestOutcome run(const Element& test) {
    PlanTestOutcome outcome;
    outcome.name = test.attribute("Name")->value;
    HarnessOptions options;
    options.team.trace = true;
    for (const Element& step : test.children) {
      if (step.name == "Setup") {
        setup(step, options, outcome);
      }
    }
    if (!outcome.passed()) {
      return outcome;
    }
    team_ = std::make_unique<TeamHarness>(plans_, roster_, options);
    for (const Element& step : test.children) {
      if (step.name == "Setup") {
        continue;
      }
      try {
        perform(step, outcome);
      } catch (const std::exception& e) {
        fail(outcome, step, e.what());
      }
    }
    return outcome;
  }

 private:
  void fail(PlanTestOutcome& outcome, const Element& where, const std::string& text) {
    outcome.failures.push_back(fmt::format("{}: {}", where.where.str(), text));
  }

  void setup(const Element& step, HarnessOptions& options, PlanTestOutcome& outcome) {
    if (const auto* a = step.attribute("MaxAsked")) {
      auto parsed = top::MaxAsked::parse(a->value);
      if (!parsed) {
        fail(outcome, step,
             fmt::format("MaxAsked '{}' is not a count, a percentage or "
                         "'infinite'",
                         a->value));
      } else {
        options.team.params.max_asked = *parsed;
      }
    }
    std::vector<Diagnostic> checked_at_load;
    if (const auto seed = count_of(step, "Seed")) {
      options.team.seed = static_cast<std::uint64_t>(*seed);
    }
    if (const auto latency = seconds_of(step, "Latency")) {
      options.team.link.latency = *latency;
    }
    if (const auto loss = probability_attribute(step, "Loss", checked_at_load)) {
      options.team.link.loss = *loss;
    }
  }

  std::string attr(const Element& e, std::string_view name) {
    const auto* a = e.attribute(name);
    return a != nullptr ? a->value : std::string();
  }

  void perform(const Element& step, PlanTestOutcome& outcome) {
    TeamHarness& team = *team_;
    const std::string& name = step.name;
    if (name == "Rap") {
      const std::string answers = attr(step, "Answers");
      const auto answer = answers == "accept"   ? ScriptedRap::Answer::Accept
                          : answers == "reject" ? ScriptedRap::Answer::Reject
                                                : ScriptedRap::Answer::Silent;
      team.rap(attr(step, "Id"))
          .answer_offers(answer, seconds_of(step, "Delay").value_or(Duration{}));
    } else if (name == "Sense") {
      Belief belief(attr(step, "Class"), attr(step, "Id"));
      for (const Element& field : step.children) {
        auto value = field_value(attr(field, "Value"), attr(field, "Type"));
        if (!value) {
          fail(outcome, field,
               fmt::format("'{}' is not a {}", attr(field, "Value"), attr(field, "Type")));
          return;
        }
        belief.set(attr(field, "Name"), std::move(*value));
      }
      team.sense(attr(step, "Rap"), std::move(belief));
    } else if (name == "Advance") {
      team.advance(seconds_of(step, "Seconds").value_or(Duration{}));
    } else if (name == "Settle") {
      if (!team.settle()) {
        fail(outcome, step,
             "the team never went idle (a role keeps circulating, or a RAP keeps "
             "the team busy): use <Advance> instead");
      }
    } else if (name == "Fail") {
      team.rap(attr(step, "Rap"))
          .fail(attr(step, "Reason").empty() ? "failed" : attr(step, "Reason"));
    } else if (name == "GiveUp") {
      team.rap(attr(step, "Rap")).give_up({attr(step, "Plan"), attr(step, "Role")});
    } else if (name == "Done") {
      team.rap(attr(step, "Rap")).done({attr(step, "Plan"), attr(step, "Role")});
    } else if (name == "Drop") {
      team.rap(attr(step, "Rap")).drop({attr(step, "Plan"), attr(step, "Role")});
    } else if (name == "Assign") {
      team.rap(attr(step, "Rap"))
          .assign({attr(step, "Plan"), attr(step, "Role")}, attr(step, "To"));
    } else if (name == "Answer") {
      ScriptedRap& rap = team.rap(attr(step, "Rap"));
      const auto& offers = rap.offers();
      auto open = std::find_if(offers.begin(), offers.end(), [](const ScriptedRap::Offer& o) {
        return !o.answered && !o.withdrawn;
      });
      if (open == offers.end()) {
        fail(outcome, step,
             fmt::format("{} has no offer waiting for an answer", attr(step, "Rap")));
        return;
      }
      const std::string accept = attr(step, "Accept");
      rap.answer(open->id, accept == "true" || accept == "1");
    } else {
      expect(step, outcome);
    }
  }

  void expect(const Element& step, PlanTestOutcome& outcome) {
    TeamHarness& team = *team_;
    const std::string& name = step.name;
    if (name == "ExpectPlan") {
      const auto* plan = find_plan(team, attr(step, "Proxy"), attr(step, "Plan"));
      const std::string found = plan == nullptr  ? "unknown"
                                : plan->active() ? "active"
                                                 : std::string(to_string(*plan->ended));
      if (found != attr(step, "State")) {
        fail(outcome, step,
             fmt::format("expected {} to know {} as {}, found {}", attr(step, "Proxy"),
                         attr(step, "Plan"), attr(step, "State"), found));
      }
    } else if (name == "ExpectPlans") {
      const auto active = team.active_plans(attr(step, "Template"));
      const auto expected = static_cast<std::size_t>(count_of(step, "Active").value_or(0));
      if (active.size() != expected) {
        fail(outcome, step,
             fmt::format("expected {} active {} plans, found {}: {}", expected,
                         attr(step, "Template"), active.size(), roles_text(active)));
      }
    } else if (name == "ExpectHolder") {
      const auto* plan = find_plan(team, attr(step, "Proxy"), attr(step, "Plan"));
      std::string found;
      if (plan != nullptr) {
        if (auto index = plan->role_index(attr(step, "Role"))) {
          const auto& role = plan->roles[*index];
          if (role.status == state::RoleState::Status::Assigned ||
              role.status == state::RoleState::Status::Done) {
            found = role.holder;
          }
        }
      }
      if (found != attr(step, "Rap")) {
        fail(outcome, step,
             fmt::format("expected {} to believe {}/{} is held by {}, found {}",
                         attr(step, "Proxy"), attr(step, "Plan"), attr(step, "Role"),
                         attr(step, "Rap").empty() ? "nobody" : attr(step, "Rap"),
                         found.empty() ? (plan == nullptr ? "no such plan" : "nobody") : found));
      }
    } else if (name == "ExpectHolders") {
      std::vector<std::string> holders;
      for (const auto& proxy : team.team().proxies()) {
        if (proxy->roles_held().contains(RoleRef{attr(step, "Plan"), attr(step, "Role")})) {
          holders.push_back(proxy->id());
        }
      }
      if (holders.size() != static_cast<std::size_t>(count_of(step, "Count").value_or(0))) {
        fail(outcome, step,
             fmt::format("expected {} RAP(s) to hold {}/{}, found {}: {}", attr(step, "Count"),
                         attr(step, "Plan"), attr(step, "Role"), holders.size(),
                         roles_text(holders)));
      }
    } else if (name == "ExpectMessages") {
      auto type = message_type(attr(step, "Type"));
      if (!type) {
        fail(outcome, step, fmt::format("unknown message type '{}'", attr(step, "Type")));
        return;
      }
      std::uint64_t count = 0;
      for (const auto& entry : team.team().transport().trace()) {
        if (entry.type == *type &&
            (attr(step, "From").empty() || entry.from == attr(step, "From")) &&
            (attr(step, "To").empty() || entry.to == attr(step, "To"))) {
          ++count;
        }
      }
      auto bound = [&](std::string_view a) -> std::optional<std::uint64_t> {
        const auto n = count_of(step, a);
        return n ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(*n)) : std::nullopt;
      };
      const auto exact = bound("Count");
      const auto low = bound("Min");
      const auto high = bound("Max");
      if ((exact && count != *exact) || (low && count < *low) || (high && count > *high)) {
        fail(outcome, step,
             fmt::format("expected {} {} message(s){}{}, found {}",
                         exact ? std::to_string(*exact)
                               : fmt::format("{}..{}", low ? std::to_string(*low) : "0",
                                             high ? std::to_string(*high) : "any"),
                         attr(step, "Type"),
                         attr(step, "From").empty() ? "" : " from " + attr(step, "From"),
                         attr(step, "To").empty() ? "" : " to " + attr(step, "To"), count));
      }
    } else if (name == "ExpectOffers") {
      const auto count = team.rap(attr(step, "Rap")).offers().size();
      if (count != static_cast<std::size_t>(count_of(step, "Count").value_or(0))) {
        fail(outcome, step,
             fmt::format("expected {} to have been asked {} time(s), found {}", attr(step, "Rap"),
                         attr(step, "Count"), count));
      }
    } else if (name == "ExpectTold") {
      const RoleRef role{attr(step, "Plan"), attr(step, "Role")};
      const bool told = team.rap(attr(step, "Rap")).holds(role);
      const bool expected = attr(step, "Told") == "true" || attr(step, "Told") == "1";
      if (told != expected) {
        fail(outcome, step,
             fmt::format("expected {} {} told it has {}", attr(step, "Rap"),
                         expected ? "to be" : "not to be", role.str()));
      }
    } else if (name == "ExpectAllocationRoles") {
      const auto count = team.rap(attr(step, "Rap")).holding(RoleKind::Allocation).size();
      if (count != static_cast<std::size_t>(count_of(step, "Count").value_or(0))) {
        fail(outcome, step,
             fmt::format("expected {} to hold {} role-allocation role(s), found {}",
                         attr(step, "Rap"), attr(step, "Count"), count));
      }
    }
  }

  std::string file_;
  std::shared_ptr<const top::PlanLibrary> plans_;
  std::shared_ptr<const top::Roster> roster_;
  std::unique_ptr<TeamHarness> team_;
};

}  // namespace

std::size_t PlanTestFileReport::passed() const {
  return static_cast<std::size_t>(std::count_if(
      tests.begin(), tests.end(), [](const PlanTestOutcome& t) { return t.passed(); }));
}

std::size_t PlanTestFileReport::failed() const {
  return tests.size() - passed();
}

namespace {

/// A plan-test file with the roster and plans it names, loaded and checked together.
struct LoadedTests {
  std::vector<rapteam::Diagnostic> errors;
  std::optional<xml::Document> document;
  std::shared_ptr<const top::PlanLibrary> plans;
  std::shared_ptr<const top::Roster> roster;
};

LoadedTests load_tests(const std::filesystem::path& file) {
  LoadedTests out;
  xml::ParseOptions options;
  options.schema = &plan_tests_schema();
  auto document = xml::parse_file(file, options);
  if (!document.ok()) {
    out.errors = std::move(document.errors);
    return out;
  }
  out.document = std::move(*document.value);
  const Element& root = out.document->root;
  check_numbers(root, out.errors);
  if (!out.errors.empty()) {
    return out;
  }
  const auto base = file.parent_path();
  auto resolve = [&](const Element& e) { return base / e.attribute("File")->value; };
  // A file the test names that is not there is reported where the test names it, not at 1:1 of
  // a file that does not exist.
  auto missing = [&](const Element& e) {
    std::error_code ec;
    const auto path = resolve(e);
    if (std::filesystem::is_regular_file(path, ec)) {
      return false;
    }
    out.errors.push_back({e.attribute("File")->value_where,
                          fmt::format("<{}> names '{}', which {}", e.name, path.string(),
                                      std::filesystem::exists(path, ec)
                                          ? "is not a file"
                                          : "does not exist (relative to the test file)")});
    return true;
  };
  std::vector<std::filesystem::path> plan_files;
  for (const Element& child : root.children) {
    if ((child.name == "Roster" || child.name == "Plans") && missing(child)) {
      continue;
    }
    if (child.name == "Roster") {
      auto loaded = top::load_roster(resolve(child));
      if (!loaded.ok()) {
        out.errors.insert(out.errors.end(), loaded.errors.begin(), loaded.errors.end());
      } else {
        out.roster = std::make_shared<const top::Roster>(std::move(*loaded.value));
      }
    } else if (child.name == "Plans") {
      plan_files.push_back(resolve(child));
    }
  }
  if (!out.errors.empty()) {
    return out;
  }
  auto plans = top::load_plans(plan_files);
  if (!plans.ok()) {
    out.errors.insert(out.errors.end(), plans.errors.begin(), plans.errors.end());
  } else {
    out.plans = std::make_shared<const top::PlanLibrary>(std::move(*plans.value));
  }
  if (out.errors.empty()) {
    out.errors = top::check_plans_against_roster(*out.plans, *out.roster);
  }
  return out;
}

}  // namespace

PlanTestFileCheck check_plan_test_file(const std::filesystem::path& file) {
  LoadedTests loaded = load_tests(file);
  PlanTestFileCheck check;
  check.errors = std::move(loaded.errors);
  if (loaded.document) {
    check.tests = loaded.document->root.children_named("Test").size();
  }
  return check;
}

PlanTestFileReport run_plan_test_file(const std::filesystem::path& file) {
  PlanTestFileReport report;
  report.file = file.string();
  LoadedTests loaded = load_tests(file);
  if (!loaded.errors.empty()) {
    report.errors = std::move(loaded.errors);
    return report;
  }
  for (const Element* test : loaded.document->root.children_named("Test")) {
    TestRun run(report.file, loaded.plans, loaded.roster);
    report.tests.push_back(run.run(*test));
  }
  return report;
}

}  // namespace rapteam::testing

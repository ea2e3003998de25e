#include <algorithm>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include <rapteam/interfaces/message.hpp>
#include <rapteam/state/plan_instance.hpp>
#include <rapteam/testing/plan_test_checker.hpp>

namespace rapteam::testing {

namespace {

std::string hint(std::string_view word, const std::vector<std::string>& candidates) {
  const auto best = did_you_mean(word, candidates);
  return best ? fmt::format("; did you mean '{}'?", *best) : std::string();
}

std::string listed(const std::vector<std::string>& names) {
  return names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "));
}

class Checker {
 public:
  Checker(const top::PlanLibrary& plans, const top::Roster& roster, std::vector<Diagnostic>& errors)
      : plans_(plans), roster_(roster), errors_(errors) {
    for (const auto& rap : roster.raps()) {
      raps_.push_back(rap.id);
    }
    for (const auto& plan : plans.templates()) {
      templates_.push_back(plan.name);
      for (const auto& role : plan.roles) {
        all_labels_.push_back(role.label);
      }
    }
    for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
      types_.emplace_back(to_string(static_cast<MessageType>(t)));
    }
  }

  void test(const PlanTestCase& test) {
    for (const PlanTestStep& step : test.steps) {
      this->step(step);
    }
  }

 private:
  void error(const SourceLocation& where, std::string message) {
    errors_.push_back({where, std::move(message)});
  }

  const top::RapSpec* rap(const Written& name, std::string_view attribute) {
    const top::RapSpec* spec = roster_.find_rap(name.text);
    if (spec == nullptr) {
      error(name.where, fmt::format("{}: no RAP '{}' in the roster{}", attribute, name.text,
                                    hint(name.text, raps_)));
    }
    return spec;
  }

  void expert(const Written& name, std::string_view element) {
    const top::RapSpec* spec = rap(name, "Rap");
    if (spec != nullptr && !spec->allocation_expert) {
      std::vector<std::string> experts;
      for (const auto& r : roster_.raps()) {
        if (r.allocation_expert) {
          experts.push_back(r.id);
        }
      }
      error(name.where, fmt::format("<{}> by '{}', which is not an allocation expert (roster "
                                    "AllocationExpert=\"true\"; the experts: {})",
                                    element, name.text, listed(experts)));
    }
  }

  /// "Fight Fire[location=b3]" (or "...#2", a later incarnation): the template it names, if the
  /// id is one every proxy would give an instance of it.
  const top::PlanTemplate* plan(const Written& id) {
    const auto open = id.text.find('[');
    const auto close = id.text.rfind(']');
    if (open == std::string::npos || close == std::string::npos || close < open) {
      const top::PlanTemplate* bare = plans_.find(id.text);
      error(id.where,
            fmt::format("Plan '{}' is not a plan instance: write the template and its binding, "
                        "as in '{}[{}]'{}",
                        id.text, bare != nullptr ? bare->name : "Fight Fire",
                        bare != nullptr ? example_binding(*bare) : "location=b3",
                        bare != nullptr ? "" : hint(id.text, templates_)));
      return nullptr;
    }
    const std::string name = id.text.substr(0, open);
    const std::string tail = id.text.substr(close + 1);
    if (!tail.empty() && (tail.size() < 2 || tail[0] != '#' ||
                          !std::all_of(tail.begin() + 1, tail.end(),
                                       [](unsigned char c) { return std::isdigit(c) != 0; }))) {
      error(id.where,
            fmt::format("Plan '{}': after ']' only an incarnation may follow (\"#2\")", id.text));
      return nullptr;
    }
    const top::PlanTemplate* plan = plans_.find(name);
    if (plan == nullptr) {
      error(id.where, fmt::format("Plan '{}': no plan template '{}'{}", id.text, name,
                                  hint(name, templates_)));
      return nullptr;
    }
    // The binding, as written: name=value pairs separated by commas.
    std::vector<std::string> keys;
    const std::string inside = id.text.substr(open + 1, close - open - 1);
    std::size_t at = 0;
    while (!inside.empty() && at <= inside.size()) {
      const auto comma = std::min(inside.find(',', at), inside.size());
      const std::string pair = inside.substr(at, comma - at);
      const auto eq = pair.find('=');
      if (eq == std::string::npos || eq == 0) {
        error(id.where, fmt::format("Plan '{}': '{}' is not name=value", id.text, pair));
        return nullptr;
      }
      keys.push_back(pair.substr(0, eq));
      at = comma + 1;
    }
    const std::vector<std::string> allowed = bindable(*plan);
    for (const auto& key : keys) {
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        error(id.where, fmt::format("Plan '{}': '{}' is not an input of '{}' (its inputs: {}){}",
                                    id.text, key, plan->name, listed(allowed), hint(key, allowed)));
        return nullptr;
      }
    }
    for (const auto& input : plan->input_keys) {
      if (std::find(keys.begin(), keys.end(), input) == keys.end()) {
        error(id.where,
              fmt::format("Plan '{}' does not bind '{}', an input of '{}': write '{}[{}]'", id.text,
                          input, plan->name, plan->name, example_binding(*plan)));
        return nullptr;
      }
    }
    if (!std::is_sorted(keys.begin(), keys.end()) ||
        std::adjacent_find(keys.begin(), keys.end()) != keys.end()) {
      error(id.where,
            fmt::format("Plan '{}': write the inputs once each, sorted by name, as every proxy "
                        "names the plan ('{}[{}]')",
                        id.text, plan->name, example_binding(*plan)));
      return nullptr;
    }
    return plan;
  }

  /// The keys an instance of `plan` may have bound: its inputs and, for a sub-plan, what its
  /// parents bind (how far a parent's binding reaches its child is the runtime's rule; the
  /// checker accepts any part of it).
  std::vector<std::string> bindable(const top::PlanTemplate& plan) const {
    std::vector<std::string> keys = plan.input_keys;
    if (plan.subplan_only) {
      for (const auto& parent : plans_.templates()) {
        const bool is_parent =
            std::any_of(parent.subplans.begin(), parent.subplans.end(),
                        [&](const top::SubPlanRef& ref) { return ref.template_name == plan.name; });
        if (is_parent && &parent != &plan) {
          const auto more = bindable(parent);
          keys.insert(keys.end(), more.begin(), more.end());
        }
      }
    }
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    return keys;
  }

  static std::string example_binding(const top::PlanTemplate& plan) {
    std::vector<std::string> pairs;
    for (const auto& key : plan.input_keys) {
      pairs.push_back(key + "=...");
    }
    return fmt::format("{}", fmt::join(pairs, ","));
  }

  void label(const Written& role, const top::PlanTemplate* plan) {
    std::vector<std::string> labels;
    if (plan == nullptr) {
      labels = all_labels_;
    } else {
      for (const auto& r : plan->roles) {
        labels.push_back(r.label);
      }
      if (plan->time_limit) {
        labels.emplace_back(state::kTimeLimitRole);  // the plan's meta-reasoning question
      }
    }
    if (std::find(labels.begin(), labels.end(), role.text) == labels.end()) {
      error(role.where,
            plan != nullptr
                ? fmt::format("Role: '{}' has no role labelled '{}' (its roles: {}){}", plan->name,
                              role.text, listed(labels), hint(role.text, labels))
                : fmt::format("Role: no plan has a role labelled '{}'{}", role.text,
                              hint(role.text, labels)));
    }
  }

  void message_type(const Written& type) {
    if (std::find(types_.begin(), types_.end(), type.text) == types_.end()) {
      error(type.where, fmt::format("Type: no message type '{}' (the types: {}){}", type.text,
                                    listed(types_), hint(type.text, types_)));
    }
  }

  void step(const PlanTestStep& s) {
    const std::string& n = s.element;
    // RAPs, by attribute.
    for (const std::string_view attribute : {"Proxy", "From", "To"}) {
      if (const Written* w = s.attribute(attribute)) {
        (void)rap(*w, attribute);
      }
    }
    if (n == "Rap") {
      (void)rap(*s.attribute("Id"), "Id");
    } else if (n == "Assign" || n == "Drop" || n == "Decide") {
      expert(*s.attribute("Rap"), n);
    } else if (const Written* w = s.attribute("Rap")) {
      if (!(n == "ExpectHolder" && w->text.empty())) {  // Rap="": nobody holds it
        (void)rap(*w, "Rap");
      }
    }
    if (n == "Partition") {
      for (const Written& w : s.list) {
        (void)rap(w, "Raps");
      }
    }
    // Plans and their roles.
    const top::PlanTemplate* plan = nullptr;
    bool plan_ok = true;
    if (const Written* w = s.attribute("Plan")) {
      plan = this->plan(*w);
      plan_ok = plan != nullptr;
    }
    if (const Written* role = s.attribute("Role"); role != nullptr && plan_ok) {
      label(*role, plan);
    }
    if (n == "ExpectExactlyOne" && plan != nullptr) {
      for (const Written& w : s.list) {
        label(w, plan);
      }
    }
    if (const Written* w = s.attribute("Template")) {
      if (plans_.find(w->text) == nullptr) {
        error(w->where,
              fmt::format("Template: no plan template '{}'{}", w->text, hint(w->text, templates_)));
      }
    }
    // Message types.
    if (const Written* w = s.attribute("Type"); w != nullptr && n == "ExpectMessages") {
      message_type(*w);
    }
    if (n == "ExpectOrder") {
      for (const Written& w : s.list) {
        message_type(w);
      }
    }
  }

  const top::PlanLibrary& plans_;
  const top::Roster& roster_;
  std::vector<Diagnostic>& errors_;
  std::vector<std::string> raps_;
  std::vector<std::string> templates_;
  std::vector<std::string> all_labels_;
  std::vector<std::string> types_;
};

}  // namespace

std::vector<Diagnostic> check_plan_tests(const PlanTestSuite& suite, const top::PlanLibrary& plans,
                                         const top::Roster& roster) {
  std::vector<Diagnostic> errors;
  Checker checker(plans, roster, errors);
  for (const PlanTestCase& test : suite.tests) {
    checker.test(test);
  }
  return errors;
}

}  // namespace rapteam::testing

#include "plan_library_checks.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "plan_reader.hpp"

namespace rapteam::top::detail {

namespace {

using Index = std::map<std::string, std::size_t, std::less<>>;

void check_duplicates(std::vector<PlanTemplate>& templates, std::vector<Diagnostic>& errors) {
  Index first;
  std::vector<PlanTemplate> unique;
  for (auto& t : templates) {
    if (auto it = first.find(t.name); it != first.end()) {
      errors.push_back({t.where, fmt::format("duplicate plan '{}'; first defined at {}", t.name,
                                             unique[it->second].where.str())});
      continue;
    }
    first.emplace(t.name, unique.size());
    unique.push_back(std::move(t));
  }
  templates = std::move(unique);
}

// Who uses each template as a sub-plan: (parent, reference) pairs, in load order.
using Uses = std::vector<std::vector<std::pair<std::size_t, const SubPlanRef*>>>;

// The inputs that identify an instance of each template: its own Input keys or, for a sub-plan
// with none, its parent's (it runs under the parent's whole binding; through a chain of such
// sub-plans, the nearest ancestor's with inputs). A sub-plan without inputs whose parents bind
// different inputs is an error: its instances would be about a binding one parent's beliefs never
// carry. Memoised; a cycle (reported by CycleFinder) is cut where it closes.
class EffectiveInputs {
 public:
  EffectiveInputs(const std::vector<PlanTemplate>& templates, const Uses& uses,
                  std::vector<Diagnostic>& errors)
      : templates_(templates),
        uses_(uses),
        errors_(errors),
        state_(templates.size(), kUnvisited),
        inputs_(templates.size()) {}

  const std::vector<std::string>& of(std::size_t i) {
    if (state_[i] == kDone) {
      return inputs_[i];
    }
    const PlanTemplate& t = templates_[i];
    if (state_[i] == kOnStack || !t.input_keys.empty() || uses_[i].empty()) {
      return t.input_keys;
    }
    state_[i] = kOnStack;
    const std::pair<std::size_t, const SubPlanRef*>* first = nullptr;  // a parent with inputs
    for (const auto& use : uses_[i]) {
      const auto& [parent, ref] = use;
      const std::vector<std::string>& keys = of(parent);
      if (keys.empty()) {
        continue;
      }
      if (first == nullptr) {
        first = &use;
        inputs_[i] = keys;
      } else if (keys != inputs_[i]) {
        errors_.push_back(
            {ref->where,
             fmt::format("sub-plan '{}' has no inputs of its own, so it runs under its parent's "
                         "whole binding: plan '{}' binds {}, but plan '{}' ({}) binds {}; give "
                         "'{}' inputs of its own",
                         t.name, templates_[parent].name, describe_inputs(keys),
                         templates_[first->first].name, first->second->where.str(),
                         describe_inputs(inputs_[i]), t.name)});
      }
    }
    state_[i] = kDone;
    return inputs_[i];
  }

 private:
  static constexpr int kUnvisited = 0;
  static constexpr int kOnStack = 1;
  static constexpr int kDone = 2;

  const std::vector<PlanTemplate>& templates_;
  const Uses& uses_;
  std::vector<Diagnostic>& errors_;
  std::vector<int> state_;
  std::vector<std::vector<std::string>> inputs_;
};

void check_references(std::vector<PlanTemplate>& templates, const Index& index, bool complete,
                      std::vector<Diagnostic>& errors) {
  std::vector<std::string> names;
  for (const auto& t : templates) {
    names.push_back(t.name);
  }
  Uses uses(templates.size());
  for (std::size_t p = 0; p < templates.size(); ++p) {
    for (const auto& ref : templates[p].subplans) {
      auto it = index.find(ref.template_name);
      if (it == index.end()) {
        if (complete) {
          const auto best = did_you_mean(ref.template_name, names);
          errors.push_back({ref.where, fmt::format("unknown sub-plan '{}'{}", ref.template_name,
                                                   best ? fmt::format("; did you mean '{}'?", *best)
                                                        : std::string("; no plan of that name "
                                                                      "is loaded"))});
        }
        continue;
      }
      templates[it->second].subplan_only = true;
      uses[it->second].emplace_back(p, &ref);
    }
  }
  EffectiveInputs inputs(templates, uses, errors);
  for (std::size_t c = 0; c < templates.size(); ++c) {
    const PlanTemplate& child = templates[c];
    for (const auto& [p, ref] : uses[c]) {
      // The child is instantiated with the parent's binding restricted to the child's inputs,
      // so the parent must bind every one of them.
      const PlanTemplate& parent = templates[p];
      const std::vector<std::string>& bound = inputs.of(p);
      for (const auto& key : child.input_keys) {
        if (!std::binary_search(bound.begin(), bound.end(), key)) {
          errors.push_back(
              {ref->where,
               fmt::format("sub-plan '{}' needs input '{}', which plan '{}' does not bind (it "
                           "binds {})",
                           child.name, key, parent.name, describe_inputs(bound))});
        }
      }
    }
    (void)inputs.of(c);  // a sub-plan without inputs: do its parents agree?
  }
}

// Depth-first search over sub-plan references; a reference to a plan still on the stack closes a
// cycle, reported at that reference.
class CycleFinder {
 public:
  CycleFinder(const std::vector<PlanTemplate>& templates, const Index& index,
              std::vector<Diagnostic>& errors)
      : templates_(templates), index_(index), errors_(errors), state_(templates.size(), 0) {}

  void run() {
    for (std::size_t i = 0; i < templates_.size(); ++i) {
      if (state_[i] == kUnvisited) {
        visit(i);
      }
    }
  }

 private:
  static constexpr int kUnvisited = 0;
  static constexpr int kOnStack = 1;
  static constexpr int kDone = 2;

  void visit(std::size_t i) {
    state_[i] = kOnStack;
    stack_.push_back(i);
    for (const auto& ref : templates_[i].subplans) {
      auto it = index_.find(ref.template_name);
      if (it == index_.end()) {
        continue;
      }
      const std::size_t j = it->second;
      if (state_[j] == kOnStack) {
        std::vector<std::string> path;
        for (auto k = std::find(stack_.begin(), stack_.end(), j); k != stack_.end(); ++k) {
          path.push_back("'" + templates_[*k].name + "'");
        }
        path.push_back("'" + templates_[j].name + "'");
        errors_.push_back({ref.where, fmt::format("sub-plan cycle: {}; a plan cannot contain "
                                                  "itself",
                                                  fmt::join(path, " -> "))});
      } else if (state_[j] == kUnvisited) {
        visit(j);
      }
    }
    stack_.pop_back();
    state_[i] = kDone;
  }

  const std::vector<PlanTemplate>& templates_;
  const Index& index_;
  std::vector<Diagnostic>& errors_;
  std::vector<int> state_;
  std::vector<std::size_t> stack_;
};

}  // namespace

void check_library(std::vector<PlanTemplate>& templates, bool complete,
                   std::vector<Diagnostic>& errors) {
  check_duplicates(templates, errors);
  Index index;
  for (std::size_t i = 0; i < templates.size(); ++i) {
    index.emplace(templates[i].name, i);
  }
  check_references(templates, index, complete, errors);
  CycleFinder(templates, index, errors).run();
  if (!complete) {
    return;
  }
  for (const auto& t : templates) {
    if (!t.subplan_only && t.preconditions.empty()) {
      errors.push_back({t.where, fmt::format("plan '{}' has no <Precondition> and is no other "
                                             "plan's sub-plan, so it could never start",
                                             t.name)});
    }
  }
}

}  // namespace rapteam::top::detail

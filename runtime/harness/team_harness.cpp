#include <algorithm>
#include <set>
#include <stdexcept>

#include <rapteam/testing/team_harness.hpp>

namespace rapteam::testing {

namespace {

void throw_if_any(std::vector<rapteam::Diagnostic> diagnostics) {
  if (!diagnostics.empty()) {
    throw rapteam::LoadError(std::move(diagnostics));
  }
}

template <typename T>
std::shared_ptr<const T> take(rapteam::Loaded<T> loaded) {
  if (!loaded.ok()) {
    throw rapteam::LoadError(std::move(loaded.errors));
  }
  return std::make_shared<const T>(std::move(*loaded.value));
}

}  // namespace

Binding binding(std::string name, Value value) {
  return Binding{Field{std::move(name), std::move(value)}};
}

TeamHarness TeamHarness::from_text(std::string_view roster_xml, std::string_view plans_xml,
                                   HarnessOptions options) {
  auto roster = take(top::load_roster_from_text(roster_xml, "<roster>"));
  auto plans = take(top::load_plans_from_text(plans_xml, "<plans>"));
  throw_if_any(top::check_plans_against_roster(*plans, *roster));
  return TeamHarness(std::move(plans), std::move(roster), std::move(options));
}

TeamHarness TeamHarness::from_files(const std::string& roster_file,
                                    const std::vector<std::string>& plan_files,
                                    HarnessOptions options) {
  auto roster = take(top::load_roster(roster_file));
  std::vector<std::filesystem::path> paths(plan_files.begin(), plan_files.end());
  auto plans = take(top::load_plans(paths));
  throw_if_any(top::check_plans_against_roster(*plans, *roster));
  return TeamHarness(std::move(plans), std::move(roster), std::move(options));
}

TeamHarness::TeamHarness(std::shared_ptr<const top::PlanLibrary> plans,
                         std::shared_ptr<const top::Roster> roster, HarnessOptions options)
    : settle_limit_(options.settle_limit) {
  auto custom = options.adapters;
  auto registry = options.registry ? options.registry : scripted_registry();
  proxy::AdapterFactory factory =
      [custom, registry, roster](const top::RapSpec& spec) -> std::unique_ptr<RapAdapter> {
    if (custom) {
      if (auto adapter = custom(spec)) {
        return adapter;
      }
    }
    return registry->make(spec, roster);
  };
  team_ = std::make_unique<proxy::SimulatedTeam>(std::move(plans), std::move(roster),
                                                 std::move(factory), options.team);
  team_->start();
}

ScriptedRap& TeamHarness::rap(std::string_view id) {
  auto* scripted = dynamic_cast<ScriptedRap*>(team_->proxy(id).adapter());
  if (scripted == nullptr) {
    throw std::out_of_range("RAP '" + std::string(id) + "' is not a scripted RAP");
  }
  return *scripted;
}

bool TeamHarness::settle() {
  return team_->run_until_idle(settle_limit_);
}

bool TeamHarness::drain() {
  auto& executor = team_->executor();
  std::size_t ran = 0;
  for (;;) {
    ran += executor.run_until(executor.now(), settle_limit_ - ran);
    const auto next = team_->transport().next_delivery();
    if (ran >= settle_limit_) {
      return false;
    }
    if (!next) {
      return true;
    }
    ran += executor.run_until(*next, settle_limit_ - ran);
  }
}

const state::PlanInstance* TeamHarness::plan(std::string_view proxy, std::string_view plan_template,
                                             const Binding& binding) {
  const proxy::Proxy& p = team_->proxy(proxy);
  const state::PlanInstance* latest = nullptr;
  for (std::uint32_t incarnation = 1;; ++incarnation) {
    const auto* instance = p.plan(state::plan_instance_id(plan_template, binding, incarnation));
    if (instance == nullptr) {
      return latest;
    }
    latest = instance;
  }
}

std::optional<RapId> TeamHarness::holder(std::string_view proxy, std::string_view plan_template,
                                         const Binding& binding, std::string_view label) {
  const auto* instance = plan(proxy, plan_template, binding);
  if (instance == nullptr) {
    return std::nullopt;
  }
  return team_->proxy(proxy).holder(RoleRef{instance->id, std::string(label)});
}

std::vector<RapId> TeamHarness::holders(std::string_view plan_template, const Binding& binding,
                                        std::string_view label) {
  std::vector<RapId> out;
  for (const auto& proxy : team_->proxies()) {
    const auto* instance = plan(proxy->id(), plan_template, binding);
    if (instance == nullptr || !instance->active()) {
      continue;
    }
    if (proxy->roles_held().contains(RoleRef{instance->id, std::string(label)})) {
      out.push_back(proxy->id());
    }
  }
  return out;
}

std::vector<std::string> TeamHarness::active_plans(std::string_view plan_template) {
  std::set<std::string> ids;
  for (const auto& proxy : team_->proxies()) {
    for (const auto& [id, instance] : proxy->plans()) {
      if (instance.active() && instance.plan->name == plan_template) {
        ids.insert(id);
      }
    }
  }
  return {ids.begin(), ids.end()};
}

std::uint64_t TeamHarness::messages(MessageType type) const {
  return team_->transport().counters().sent_of(type);
}

std::uint64_t TeamHarness::messages() const {
  return team_->transport().counters().total_sent();
}

std::vector<std::string> TeamHarness::trace() const {
  std::vector<std::string> lines;
  for (const auto& entry : team_->transport().trace()) {
    lines.push_back(entry.str());
  }
  return lines;
}

}  // namespace rapteam::testing

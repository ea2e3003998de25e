// A simulated team built from a roster and plans (files or inline XML), each RAP's adapter made
// through an adapter registry (by default Adapter="scripted", a ScriptedRap), with queries by name:
// the plans a proxy knows, who holds a role, how many messages of a type were sent. The C++ fixture
// (rapteam/testing.hpp) and the declarative plan tests (`rapteam test`) are both built on it. No
// GoogleTest here.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/testing/scripted_rap.hpp>
#include <rapteam/top/loader.hpp>

namespace rapteam::testing {

struct HarnessOptions {
  proxy::SimulatedTeamOptions team;
  /// The adapters the team is built with, by each RAP's Adapter="..."; null: scripted_registry()
  /// (Adapter="scripted", which also serves RAPs that name none). A name it does not register
  /// is an error (rapteam::LoadError, located, with a did-you-mean), never a silent fallback.
  std::shared_ptr<const proxy::AdapterRegistry> registry;
  /// Adapters a test makes itself, asked first; return null to leave a RAP to the registry.
  proxy::AdapterFactory adapters;
  /// Bound on tasks run by settle(): a team that keeps itself busy forever fails the test
  /// rather than hanging it.
  std::size_t settle_limit = 1'000'000;
};

class TeamHarness {
 public:
  /// Loads the roster and plans from text (as if from the files named in diagnostics) and
  /// checks them against each other. Throws rapteam::LoadError with every diagnostic on a mistake.
  static TeamHarness from_text(std::string_view roster_xml, std::string_view plans_xml,
                               HarnessOptions options = {});
  /// The same from files; several plan files form one library.
  static TeamHarness from_files(const std::string& roster_file,
                                const std::vector<std::string>& plan_files,
                                HarnessOptions options = {});

  TeamHarness(std::shared_ptr<const top::PlanLibrary> plans,
              std::shared_ptr<const top::Roster> roster, HarnessOptions options = {});

  /// The scripted RAP of `id`; throws std::out_of_range when that RAP has another adapter.
  ScriptedRap& rap(std::string_view id);
  proxy::Proxy& proxy(std::string_view id) { return team_->proxy(id); }
  proxy::SimulatedTeam& team() { return *team_; }

  /// `id`'s RAP senses a belief; nothing runs until the clock moves.
  void sense(std::string_view id, Belief belief) { team_->sense(id, std::move(belief)); }
  /// Runs everything due within `duration` of simulated time.
  void advance(Duration duration) { team_->run_for(duration); }
  /// Runs until nothing is left to do, timers included (the clock jumps to each one); returns
  /// false if the settle limit was hit first.
  bool settle();
  /// What a declarative <Settle/> does: runs what is due now and what follows from it, moving the
  /// clock only as far as the messages in flight need to arrive (a timer due on the way fires); a
  /// timer due after the last message (a time limit, an offer's timeout, a recirculation delay, a
  /// scripted RAP's delayed answer) waits for advance(). Returns false if the settle limit was
  /// hit first (the team keeps messages going for ever).
  bool drain();
  TimePoint now() { return team_->executor().now(); }

  /// The plan instance a proxy knows for a template and binding (the latest incarnation).
  const state::PlanInstance* plan(std::string_view proxy, std::string_view plan_template,
                                  const Binding& binding);
  /// The holder of a role as `proxy` believes it, if any.
  std::optional<RapId> holder(std::string_view proxy, std::string_view plan_template,
                              const Binding& binding, std::string_view label);
  /// The RAPs whose proxies believe their own RAP holds the role (more than one is a double
  /// allocation).
  std::vector<RapId> holders(std::string_view plan_template, const Binding& binding,
                             std::string_view label);
  /// Active plan instances of a template across the team (distinct identities).
  std::vector<std::string> active_plans(std::string_view plan_template);

  std::uint64_t messages(MessageType type) const;
  std::uint64_t messages() const;
  /// Every message so far, one line each (needs HarnessOptions::team.trace).
  std::vector<std::string> trace() const;

 private:
  std::unique_ptr<proxy::SimulatedTeam> team_;
  std::size_t settle_limit_;
};

/// A one-field binding, the common case: binding("location", "b3").
Binding binding(std::string name, Value value);

}  // namespace rapteam::testing

// The fire chief (seed 003, sections 2 and 5.2): a person, the team's role-allocation expert. His
// proxy accepts the role-allocation roles escalated to him and hands each to him as a task
// (Perform="ask"); he assigns a RAP to the role (RapContext::assign), or does nothing and so holds
// it until it is filled or its plan ends. Two ways to play him:
//  - SimulatedChief: a ChiefProfile (response probability, response delay, decision quality)
//    choosing by what his proxy's view shows (RapContext::teammates), as Table 3's chiefs A-C;
//  - TerminalChief: a real person at a terminal who sees the pending tasks with each brigade's
//    distance, water and current role (the seed's interface, section 5.2) and picks.
#pragma once

#include <cstdint>
#include <functional>
#include <istream>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/rescue/ids.hpp>
#include <rapteam/rescue/rng.hpp>
#include <rapteam/rescue_team/capability_model.hpp>
#include <rapteam/rescue_team/headquarters.hpp>
#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/rescue_team/role_journal.hpp>

namespace rapteam::rescue_team {

/// A chief that acts between scenario steps (a person at a terminal) rather than on his proxy's
/// clock.
class InteractiveRap {
 public:
  virtual ~InteractiveRap() = default;
  /// Called after the proxies ran for a step; may call back into the context (assign, drop).
  virtual void between_steps(int step) = 0;
};

/// Where a chief asks to see the fires of his tasks (a camera director: CityCamera). Called on
/// his proxy's executor.
class FireWatcher {
 public:
  virtual ~FireWatcher() = default;
  /// He holds an allocation task for a role about `building`.
  virtual void watch(const RoleRef& task, rescue::BuildingId building) = 0;
  /// He no longer holds it.
  virtual void unwatch(const RoleRef& task) = 0;
};

/// What the chief knows of a building: read from his own proxy's blackboard (chief_intel).
using ChiefKnowledge = std::function<BuildingIntel(rescue::BuildingId)>;

/// The building a Fight Fire plan instance is about, from its id ("Fight Fire[location=b3]").
std::optional<rescue::BuildingId> building_of_plan(std::string_view plan_id);

/// A simulated fire chief (docs/rescue.md, "The seed's experiment in the seed's regime"): per
/// task he responds with his profile's probability after a delay that grows with his queue; he
/// derives the task's priority from his knowledge and posts it as a Priority belief on his
/// proxy; he assigns the best free capable brigade, or reassigns the busy brigade on the least
/// important fire when the task matters more by the margin, or holds the task until his proxy
/// tells him a brigade is free (teammate_free), then assigns it to his most important held task
/// (among equals, the one that brigade is nearest to).
class SimulatedChief final : public RapAdapter {
 public:
  SimulatedChief(std::string id, ChiefProfile profile, std::uint64_t seed, RoleJournal& journal,
                 PriorityRule rule = {});

  /// Where he reads what he knows; without one he knows nothing (every fire keeps the plan's
  /// priority). Called on his proxy's executor.
  void set_knowledge(ChiefKnowledge knowledge) { knowledge_ = std::move(knowledge); }

  /// From now on he asks `watcher` to see the fire of every fire-fighting task he holds, from
  /// when it reaches him until it is revoked; null: nobody. `watcher` must outlive his tasks.
  void set_watcher(FireWatcher* watcher) { watcher_ = watcher; }

  void attach(RapContext& context) override { context_ = &context; }
  /// His proxy only asks him with Policy="ask": he takes every role-allocation role.
  void offer(OfferId offer, const RoleInfo& role) override;
  void assigned(const RoleInfo& role) override;
  void revoked(const RoleInfo& role, RevokeReason reason) override;
  void teammate_free(const RapId& teammate, const std::vector<RoleRef>& roles) override;

  /// Tasks he was given, the ones he acted on, and of those the reassignments of a busy brigade.
  std::uint64_t tasks_received() const { return received_; }
  std::uint64_t tasks_acted_on() const { return acted_; }
  std::uint64_t reassignments() const { return reassigned_; }
  /// Tasks he decided to act on and holds for want of a brigade.
  std::size_t held() const { return held_.size(); }

  /// The priority he gives a fire in `building` from what he knows now.
  double priority_of(rescue::BuildingId building) const;

 private:
  struct Choice {
    RapId rap;
    bool reassign = false;
  };
  double task_priority(const RoleInfo& role);
  void schedule_act(const RoleInfo& role);
  void act(const RoleInfo& role);
  /// The brigade his view suggests (see the class comment); nullopt: hold.
  std::optional<Choice> choose(double priority, const std::vector<TeammateView>& views);

  std::string id_;
  ChiefProfile profile_;
  rescue::Rng rng_;
  RoleJournal& journal_;
  RapContext* context_ = nullptr;
  FireWatcher* watcher_ = nullptr;
  PriorityRule rule_;
  ChiefKnowledge knowledge_;
  std::map<RoleRef, Executor::TimerId> pending_;  // tasks he will act on, when
  std::map<RoleRef, RoleInfo> held_;              // tasks he acted on and holds
  std::map<rescue::BuildingId, double> posted_;   // Priority beliefs he posted
  std::uint64_t received_ = 0;
  std::uint64_t acted_ = 0;
  std::uint64_t reassigned_ = 0;
};

/// A real person at a terminal: after each step, if tasks are pending, lists them with every
/// capable teammate's distance to the fire, water and current role, and reads a choice per task:
/// a number picks that teammate, "d" drops the task, an empty line holds it, "q" holds everything
/// and stops asking (as does the end of input).
class TerminalChief final : public RapAdapter, public InteractiveRap {
 public:
  TerminalChief(std::string id, std::istream& in, std::ostream& out, RoleJournal& journal,
                std::shared_ptr<const RescueCapabilityModel> model);

  /// As SimulatedChief::set_watcher: he asks to see the fire of every task he holds.
  void set_watcher(FireWatcher* watcher) { watcher_ = watcher; }

  void attach(RapContext& context) override { context_ = &context; }
  void offer(OfferId offer, const RoleInfo& role) override;
  void assigned(const RoleInfo& role) override;
  void revoked(const RoleInfo& role, RevokeReason reason) override;
  void between_steps(int step) override;

 private:
  std::string id_;
  std::istream& in_;
  std::ostream& out_;
  RoleJournal& journal_;
  std::shared_ptr<const RescueCapabilityModel> model_;
  RapContext* context_ = nullptr;
  FireWatcher* watcher_ = nullptr;
  std::vector<RoleInfo> pending_;
  bool quit_ = false;
};

}  // namespace rapteam::rescue_team

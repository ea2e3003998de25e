// What one proxy knows of its teammates (seed 003, section 4.1: "from what this proxy knows"):
// the roster is shared, and on top of it each proxy keeps sparse, dynamic knowledge learned from
// messages - capability reports, the roles it saw teammates take, and the role-allocation roles it
// passed on and has not heard back about. Only teammates it has heard of take memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/core/time.hpp>
#include <rapteam/interfaces/message.hpp>
#include <rapteam/state/interval_set.hpp>
#include <rapteam/state/team_context.hpp>

namespace rapteam::state {

struct KnownRap {
  bool reported = false;  ///< a CapabilityInfo arrived
  std::uint32_t reported_load = 0;
  std::uint32_t released_since_report = 0;  ///< roles seen given up after the last report
  TimePoint reported_at{};
  std::vector<std::pair<std::string, double>> capabilities;  ///< reported overrides
  std::vector<Field> state;                                  ///< reported state
  bool available = true;
  std::set<RoleRef> held;      ///< roles this proxy saw it take and not give up
  std::uint32_t pending = 0;   ///< role-allocation roles passed to it, not yet resolved
  bool walk_excluded = false;  ///< cached: not "plainly free" (see TeamKnowledge::plainly_free)

  /// A reported capability, if any.
  const double* capability(std::string_view name) const;
};

class TeamKnowledge {
 public:
  /// The roster this knowledge is about (capacities, teams): set once, before use.
  void attach(const TeamContext& team) { team_ = &team; }

  const KnownRap* find(std::size_t rap) const;
  /// The entry of `rap`, created on first use. Callers that change what it holds call
  /// refresh(rap) afterwards.
  KnownRap& at(std::size_t rap) { return known_[rap]; }
  void refresh(std::size_t rap);

  /// The load this proxy expects `rap` to have: what it last reported, less the roles seen given
  /// up since, or what it was seen taking (the larger), plus what was passed to it since.
  std::uint32_t estimated_load(std::size_t rap) const;
  /// The same from the entry find() returned (null: nothing known, 0).
  static std::uint32_t estimated_load(const KnownRap* known);

  void apply(std::size_t rap, const CapabilityReport& report, TimePoint at);
  void note_holder(const RoleRef& role, std::size_t rap);
  void note_released(const RoleRef& role, std::size_t rap);

  /// A role-allocation role for `role` was passed to `rap`; resolved once the role's holder is
  /// known, the pass comes back, or it expires.
  void note_pass(const RoleRef& role, std::size_t rap, TimePoint at);
  void resolve_pass(const RoleRef& role);
  /// Forgets passes older than `timeout`: the receiver passed them on and nobody told us.
  void expire_passes(TimePoint now, Duration timeout);
  /// The roles whose role-allocation roles were passed to `rap` and not yet resolved.
  std::vector<RoleRef> passes_to(std::size_t rap) const;

  std::size_t size() const { return known_.size(); }

  /// "Plainly free": expected below capacity, not known to have failed, and without reported
  /// capabilities (which select() scores one by one). Everyone this proxy never heard of is.
  bool plainly_free(std::size_t rap) const;
  /// RAPs that reported capabilities of their own.
  const std::set<std::size_t>& rescored() const { return rescored_; }

  /// For select()'s walk over a candidate list (TeamContext::capable): the positions in it of the
  /// RAPs that are not plainly free. Built on first use from what is known, kept up to date by
  /// refresh(); a proxy that never selects from a list never builds one.
  /// `capability` names what the list ranks by (TeamContext::capable's argument).
  const IntervalSet& not_free_positions(const std::vector<CapableRap>& list,
                                        std::string_view capability) const;

 private:
  struct WalkIndex {
    const std::vector<CapableRap>* list;
    std::string capability;
    IntervalSet not_free;
  };
  /// The position of `rap` in the index's list, if it is there.
  std::optional<std::size_t> position(const WalkIndex& index, std::size_t rap) const;

  struct Pass {
    std::size_t rap;
    TimePoint at;
  };
  const TeamContext* team_ = nullptr;
  std::unordered_map<std::size_t, KnownRap> known_;
  std::map<RoleRef, Pass> passes_;
  std::set<std::size_t> rescored_;
  // A cache derived from known_: mutable so that select() stays a query.
  mutable std::map<const std::vector<CapableRap>*, WalkIndex> walk_;
};

}  // namespace rapteam::state

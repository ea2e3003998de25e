// The parameters of a proxy's coordination, allocation and autonomy reasoning that are not
// per-team (those are in the roster's <Team>) or per-RAP (the roster's <Rap>/<Autonomy>).
#pragma once

#include <cstddef>
#include <optional>

#include <rapteam/core/time.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::coordination {

struct Params {
  /// Which beliefs may instantiate a plan on this proxy (docs/top-language.md, "Instantiation"):
  /// AnyProxy (the default): a belief its RAP sensed or that was put on its blackboard by its
  /// owner (Proxy::inject, of any origin); SensedOnly: only a belief its own RAP sensed
  /// (Origin::Rap). Under both, the evidence a teammate's plan-ended carries starts no plan: it
  /// informs (it is remembered and may end other plans) and the teammate that saw it starts what
  /// it starts.
  enum class Instantiation { AnyProxy, SensedOnly };
  Instantiation instantiation = Instantiation::AnyProxy;

  /// Overrides every team's maxAsked (the experiment's --max-asked).
  std::optional<top::MaxAsked> max_asked;

  /// A role-allocation role passed to a teammate counts towards its expected load until its
  /// holder is known, or for this long.
  Duration pass_memory = std::chrono::seconds(30);

  /// CapabilityInformation is rate-bounded per proxy: after a report, the next one goes no sooner
  /// than this (a change in between is weighed again, and sent if still worth it, when the
  /// interval ends). docs/communication.md, "communicate?".
  Duration capability_interval = std::chrono::seconds(10);

  /// How many changes one event may cause before the proxy stops with an error: the bound on
  /// "until nothing changes" (architecture: a plan set that never settles stops clearly).
  std::size_t settle_bound = 100000;
};

}  // namespace rapteam::coordination

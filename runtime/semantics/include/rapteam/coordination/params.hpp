// The parameters of a proxy's coordination, allocation and autonomy reasoning that are not
// per-team (those are in the roster's <Team>) or per-RAP (the roster's <Rap>/<Autonomy>).
#pragma once

#include <cstddef>
#include <optional>

#include <rapteam/core/time.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::coordination {

struct Params {
  /// Which proxies may instantiate a plan (issue: "which proxies may instantiate is a policy"):
  /// any proxy whose beliefs satisfy the precondition, or only one whose own RAP sensed the
  /// triggering belief.
  enum class Instantiation { AnyProxy, SensedOnly };
  Instantiation instantiation = Instantiation::AnyProxy;

  /// Overrides every team's maxAsked (the experiment's --max-asked).
  std::optional<top::MaxAsked> max_asked;

  /// A role-allocation role passed to a teammate counts towards its expected load until its
  /// holder is known, or for this long.
  Duration pass_memory = std::chrono::seconds(30);

  /// How many changes one event may cause before the proxy stops with an error: the bound on
  /// "until nothing changes" (architecture: a plan set that never settles stops clearly).
  std::size_t settle_bound = 100000;
};

}  // namespace rapteam::coordination

// The role-allocation workload of the runtime issue, as a reusable run: one template FightFire
// with one role, triggered by R Fire beliefs; N proxies able to fight fires, each holding at most C
// roles; optionally one more proxy, unable to fight fires, that senses every fire so that every
// role must travel. Without it, fire j is sensed by proxy j mod N. Used by
// `rapteam bench allocate` and by the Google Benchmark in bench/runtime/.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include <rapteam/core/belief.hpp>
#include <rapteam/interfaces/message.hpp>
#include <rapteam/top/plan_model.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::testing {

struct AllocationWorkload {
  std::size_t proxies = 50;
  std::size_t roles = 1000;
  std::size_t capacity = 20;
  bool observer = false;
  top::MaxAsked max_asked = top::MaxAsked::infinite();
  std::uint64_t seed = 1;
  /// Simulated time the run may take; a run that has not allocated everything by then stops.
  Duration horizon = std::chrono::minutes(10);
};

struct AllocationResult {
  std::size_t proxies = 0;  ///< proxies able to fight fires (the observer not counted)
  std::size_t roles = 0;
  std::size_t allocated = 0;   ///< roles held by exactly one RAP
  std::size_t duplicates = 0;  ///< roles held by more than one RAP
  double seconds = 0;          ///< wall-clock time of the run, set-up excluded
  double simulated_seconds = 0;
  std::uint64_t messages = 0;
  std::array<std::uint64_t, kMessageTypeCount> messages_by_type{};

  /// {"proxies", "roles", "allocated", "duplicates", "seconds", "messages", "messages_by_type"}
  std::string json() const;
};

/// The largest workload `rapteam bench allocate` runs, chosen so that its memory estimate stays
/// within kMaxWorkloadBytes (docs/role-allocation.md, "Memory budget").
inline constexpr std::size_t kMaxWorkloadProxies = 200'000;
inline constexpr std::size_t kMaxWorkloadRoles = 400'000;
inline constexpr std::size_t kMaxWorkloadBytes = std::size_t{4} << 30;

/// An upper estimate of the workload's peak memory in bytes: measured at about 3 KB per proxy
/// and 3.5 KB per role (5.5 KB with the observer, whose roles all travel), rounded up to 4 KiB
/// and 8 KiB, plus 32 MiB for the program itself.
[[nodiscard]] std::size_t estimated_peak_bytes(const AllocationWorkload& workload);

/// The workload's plan library (the FightFire template) and roster (brigade-0 .. brigade-N-1, and
/// the observer if asked), for a run of the same workload on another transport.
std::shared_ptr<const top::PlanLibrary> allocation_plans();
std::shared_ptr<const top::Roster> allocation_roster(const AllocationWorkload& workload);
/// Fire j (0 <= j < roles): the proxy that senses it, and the belief it senses.
std::pair<RapId, Belief> allocation_fire(const AllocationWorkload& workload, std::size_t j);

/// Runs the workload; `progress`, if given, is called now and then with roles allocated so far.
AllocationResult run_allocation_workload(const AllocationWorkload& workload,
                                         const std::function<void(std::size_t)>& progress = {});

}  // namespace rapteam::testing

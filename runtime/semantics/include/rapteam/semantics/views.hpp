// What a proxy lets the world outside its rules see: the counts it reports and read-only views of
// its role-allocation tasks. The state the rules change (ProxyState) and the rules themselves
// (Semantics) are internal to the runtime; rapteam::proxy::Proxy answers queries in these terms.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include <rapteam/interfaces/message.hpp>

namespace rapteam::proxy {

/// Where a role-allocation role held by a proxy stands (seed 003, Algorithms 2 and 3).
enum class TaskStage {
  Deciding,    ///< about to offer to its own RAP (Algorithm 3, line 6)
  AskingRap,   ///< waiting for its RAP's answer (Algorithm 2, line 5)
  Performing,  ///< its RAP (an allocation expert) took the allocation role and performs it
  Waiting,     ///< nobody to pass it to right now; retried after a delay
};

std::string_view to_string(TaskStage s);

/// A role-allocation role a proxy holds: r' (level 1) allocates the domain role `role`, r''
/// (level 2) allocates r', and so on.
struct TaskView {
  RoleRef role;
  std::uint32_t level = 1;
  TaskStage stage = TaskStage::Deciding;
  std::uint32_t round = 0;   ///< maxAsked = infinite: completed rounds of the capable RAPs
  std::vector<RapId> asked;  ///< asked(r) at this level, in the order they were asked
};

/// Counts that summaries and experiments report. Each only grows over a proxy's life.
struct ProxyCounters {
  std::uint64_t plans_instantiated = 0;
  std::uint64_t roles_accepted = 0;          ///< domain roles its RAP took
  std::uint64_t allocation_roles_taken = 0;  ///< allocation roles an expert RAP here took
  std::uint64_t allocations_performed = 0;   ///< assignments an expert here made
  std::uint64_t escalations = 0;
  std::uint64_t offers_to_rap = 0;
  std::uint64_t rap_timeouts = 0;
  std::uint64_t conflicts_resolved = 0;
  std::uint64_t settle_failures = 0;
};

}  // namespace rapteam::proxy

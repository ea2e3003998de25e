#include "warehouse_robot.hpp"

#include <chrono>
#include <cstdio>
#include <variant>

#include <rapteam/core/parameters.hpp>

namespace warehouse {

using namespace rapteam;

void Robot::attach(RapContext& context) {
  context_ = &context;  // first call, once: every other call comes after it
}

void Robot::offer(OfferId offer, const RoleInfo& role) {
  // Allocation roles come only to an allocation expert (AllocationExpert="true" in the roster):
  // take them. A domain role: take it if free. The proxy already checked capability and
  // capacity; a real robot would check its battery here. The answer may come at once (as here),
  // later, or never: the proxy copes with all three.
  const bool take = role.kind != RoleKind::Domain || working_ == 0;
  context_->answer(offer, take);
}

void Robot::withdraw(OfferId) {
  // The offer was taken back before it was answered (here, never: we answer at once).
}

void Robot::assigned(const RoleInfo& role) {
  if (role.kind == RoleKind::Allocation) {
    expert(role);
    return;
  }
  if (role.kind != RoleKind::Domain) {
    return;  // a time-limit question; this robot has no opinion (the proxy asks again)
  }
  ++working_;
  std::printf("%7.2fs  %-10s starts %s\n", to_seconds(context_->now()), context_->rap().c_str(),
              role.role.str().c_str());
  // Work takes time: schedule the rest on the proxy's executor, never sleep. The executor is the
  // simulated clock in tests and in-process runs, and the wall clock in a deployment.
  const auto half =
      std::chrono::duration_cast<Duration>(std::chrono::duration<double>(work_seconds_ / 2));
  const RoleRef ref = role.role;
  const bool packing = role.name == "Pack";
  const Binding binding = role.binding;
  const std::uint64_t epoch = epoch_;
  context_->executor().schedule_after(half, [this, ref, epoch] {
    if (epoch == epoch_) {
      context_->progress(ref, 0.5);
    }
  });
  context_->executor().schedule_after(2 * half, [this, ref, packing, binding, epoch] {
    if (epoch != epoch_) {
      return;  // the role was revoked meanwhile
    }
    context_->done(ref);
    if (packing) {
      // What the RAP senses becomes a belief on its proxy's blackboard; here the order shipped,
      // which achieves the plan (its postcondition) for the whole team.
      const std::string order = std::get<std::string>(binding.front().value);
      context_->observe(Belief("Order", order).set("order", order).set("shipped", true));
    }
  });
}

void Robot::revoked(const RoleInfo& role, RevokeReason) {
  if (role.kind == RoleKind::Domain) {
    --working_;
    ++finished_;
    ++epoch_;
  }
}

void Robot::expert(const RoleInfo& allocation) {
  // An allocation expert sees the teammates that could take the role, most capable first, and
  // gives it to one (assign), drops it, or holds it by doing nothing.
  for (const TeammateView& mate : context_->teammates(allocation.role)) {
    if (mate.available && mate.load < mate.capacity) {
      std::printf("%7.2fs  %-10s gives %s to %s\n", to_seconds(context_->now()),
                  context_->rap().c_str(), allocation.role.str().c_str(), mate.id.c_str());
      context_->assign(allocation.role, mate.id);
      return;
    }
  }
}

void register_adapters(proxy::AdapterRegistry& registry) {
  // Field by field rather than designated initializers: -Wextra warns about the ones left out.
  ParameterSpec work;
  work.name = "work_seconds";
  work.type = ParameterType::Number;
  work.low = 0;
  work.low_open = true;  // more than 0 seconds
  work.high = 3600;
  work.default_value = "10";
  work.doc = "how long one role takes it, in seconds";
  AdapterManifest manifest;
  manifest.name = kAdapterName;
  manifest.doc = "a warehouse robot (examples/adapter)";
  manifest.parameters = {work};
  registry.add(manifest, [manifest](const top::RapSpec& spec,
                                    const std::shared_ptr<const top::Roster>&) {
    // The reader checks every parameter against the manifest (a typo is a located error).
    const ParameterReader read(manifest, spec.parameters, spec.where, "warehouse robot", spec.id);
    return std::make_unique<Robot>(read.number("work_seconds", 10));
  });
}

}  // namespace warehouse

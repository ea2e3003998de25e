#include <algorithm>
#include <stdexcept>

#include <rapteam/testing/scripted_rap.hpp>

namespace rapteam::testing {

RapContext& ScriptedRap::context() {
  if (context_ == nullptr) {
    throw std::logic_error("the scripted RAP's proxy has not started");
  }
  return *context_;
}

void ScriptedRap::offer(OfferId offer, const RoleInfo& role) {
  offers_.push_back(Offer{offer, role, context().now()});
  if (answer_ == Answer::Silent) {
    return;
  }
  const bool accept = answer_ == Answer::Accept;
  if (delay_ == Duration::zero()) {
    answer(offer, accept);
    return;
  }
  context().executor().schedule_after(delay_, [this, offer, accept] { answer(offer, accept); });
}

void ScriptedRap::answer(OfferId offer, bool accept) {
  auto it =
      std::find_if(offers_.begin(), offers_.end(), [&](const Offer& o) { return o.id == offer; });
  if (it != offers_.end()) {
    it->answered = accept;
  }
  context().answer(offer, accept);
}

void ScriptedRap::drop(const RoleRef& role) {
  for (const auto& told : told_) {
    if (told.role.kind == RoleKind::Allocation && told.role.role == role) {
      revocations_.push_back(Revocation{told.role, RevokeReason::Withdrawn, context().now()});
      break;
    }
  }
  context().drop(role);
}

void ScriptedRap::withdraw(OfferId offer) {
  for (auto& o : offers_) {
    if (o.id == offer) {
      o.withdrawn = true;
    }
  }
}

void ScriptedRap::assigned(const RoleInfo& role) {
  told_.push_back(Told{role, context().now()});
}

void ScriptedRap::revoked(const RoleInfo& role, RevokeReason reason) {
  revocations_.push_back(Revocation{role, reason, context().now()});
}

std::vector<RoleInfo> ScriptedRap::holding(RoleKind kind) const {
  // Each revocation cancels one telling of the same role: a role told again later counts again.
  std::vector<RoleInfo> held;
  for (const auto& told : told_) {
    if (told.role.kind != kind) {
      continue;
    }
    auto same = [&](const RoleInfo& r) { return r.role == told.role.role && r.kind == kind; };
    if (std::any_of(held.begin(), held.end(), same)) {
      continue;
    }
    const auto tellings =
        std::count_if(told_.begin(), told_.end(), [&](const Told& t) { return same(t.role); });
    const auto revocations = std::count_if(revocations_.begin(), revocations_.end(),
                                           [&](const Revocation& r) { return same(r.role); });
    if (tellings > revocations) {
      held.push_back(told.role);
    }
  }
  return held;
}

bool ScriptedRap::holds(const RoleRef& role) const {
  const auto held = holding(RoleKind::Domain);
  return std::any_of(held.begin(), held.end(), [&](const RoleInfo& r) { return r.role == role; });
}

void register_adapters(proxy::AdapterRegistry& registry) {
  registry.add(
      {.name = std::string(kScriptedAdapter),
       .doc = "a RAP a test drives by hand or by script (rapteam::testing::ScriptedRap)",
       .parameters = {}},
      [](const top::RapSpec& /*spec*/, const std::shared_ptr<const top::Roster>& /*roster*/) {
        return std::make_unique<ScriptedRap>();
      });
}

std::shared_ptr<const proxy::AdapterRegistry> scripted_registry() {
  auto registry = std::make_shared<proxy::AdapterRegistry>();
  register_adapters(*registry);
  registry->serve_unnamed_with(kScriptedAdapter);
  return registry;
}

}  // namespace rapteam::testing

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <string>

#include <rapteam/testing/scripted_rap.hpp>

namespace rapteam::testing {

RapContext& ScriptedRap::context() {
  if (context_ == nullptr) {
    throw std::logic_error("the scripted RAP's proxy has not started");
  }
  return *context_;
}

namespace {

std::string_view kind_name(RoleKind kind) {
  switch (kind) {
    case RoleKind::Domain:
      return "domain";
    case RoleKind::Allocation:
      return "allocation";
    case RoleKind::MetaReasoning:
      return "meta-reasoning";
  }
  return "domain";
}

std::string_view reason_name(RevokeReason reason) {
  switch (reason) {
    case RevokeReason::PlanEnded:
      return "plan ended";
    case RevokeReason::Reassigned:
      return "reassigned";
    case RevokeReason::Withdrawn:
      return "withdrawn";
    case RevokeReason::Filled:
      return "filled";
    case RevokeReason::PartnerLost:
      return "paused: an AND partner lost its holder";
  }
  return "withdrawn";
}

std::string describe(const RoleInfo& role) {
  return role.role.str() + " (" + std::string(kind_name(role.kind)) + ")";
}

}  // namespace

void ScriptedRap::note(const std::string& line) const {
  if (observer_) {
    observer_(line);
  }
}

void ScriptedRap::let_go(const RoleRef& role, RoleKind kind) {
  std::erase_if(held_, [&](const RoleInfo& r) { return r.role == role && r.kind == kind; });
}

void ScriptedRap::offer(OfferId offer, const RoleInfo& role) {
  offers_.push_back(Offer{offer, role, context().now()});
  note("offered " + describe(role) + ", offer " + std::to_string(offer));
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
  note((accept ? "accepts offer " : "rejects offer ") + std::to_string(offer));
  context().answer(offer, accept);
}

void ScriptedRap::fail(const std::string& reason) {
  note("fails: " + reason);
  held_.clear();
  context().failed(reason);
}

void ScriptedRap::give_up(const RoleRef& role, const std::string& reason) {
  note("gives up " + role.str() + ": " + reason);
  let_go(role, RoleKind::Domain);
  context().give_up(role, reason);
}

void ScriptedRap::done(const RoleRef& role) {
  note("is done with " + role.str());
  let_go(role, RoleKind::Domain);
  context().done(role);
}

void ScriptedRap::progress(const RoleRef& role, double fraction) {
  note("reports progress " + std::to_string(fraction) + " on " + role.str());
  context().progress(role, fraction);
}

void ScriptedRap::assign(const RoleRef& role, const RapId& rap) {
  note("assigns " + role.str() + " to " + rap);
  context().assign(role, rap);
}

void ScriptedRap::drop(const RoleRef& role) {
  note("drops " + role.str());
  for (const auto& told : told_) {
    if (told.role.kind == RoleKind::Allocation && told.role.role == role) {
      revocations_.push_back(Revocation{told.role, RevokeReason::Withdrawn, context().now()});
      break;
    }
  }
  let_go(role, RoleKind::Allocation);
  context().drop(role);
}

void ScriptedRap::decide(const std::string& plan, std::optional<Termination> end) {
  note("decides " + plan + ": " + (end ? std::string(to_string(*end)) : "continue"));
  context().decide(plan, end);
}

void ScriptedRap::report_capability(const std::string& capability, double value) {
  note("reports capability " + capability + " = " + std::to_string(value));
  context().report_capability(capability, value);
}

void ScriptedRap::report_state(std::vector<Field> state) {
  note("reports its state (" + std::to_string(state.size()) + " fields)");
  context().report_state(std::move(state));
}

void ScriptedRap::withdraw(OfferId offer) {
  for (auto& o : offers_) {
    if (o.id == offer) {
      o.withdrawn = true;
    }
  }
  note("offer " + std::to_string(offer) + " withdrawn");
}

void ScriptedRap::assigned(const RoleInfo& role) {
  told_.push_back(Told{role, context().now()});
  let_go(role.role, role.kind);  // told twice without a revocation: held once
  held_.push_back(role);
  note("told it has " + describe(role));
}

void ScriptedRap::revoked(const RoleInfo& role, RevokeReason reason) {
  revocations_.push_back(Revocation{role, reason, context().now()});
  // A paused AND role (RevokeReason::PartnerLost) stops counting until the RAP is told it again.
  let_go(role.role, role.kind);
  note("no longer has " + describe(role) + ": " + std::string(reason_name(reason)));
}

std::vector<RoleInfo> ScriptedRap::holding(RoleKind kind) const {
  std::vector<RoleInfo> held;
  std::copy_if(held_.begin(), held_.end(), std::back_inserter(held),
               [&](const RoleInfo& r) { return r.kind == kind; });
  return held;
}

bool ScriptedRap::holds(const RoleRef& role) const {
  return std::any_of(held_.begin(), held_.end(), [&](const RoleInfo& r) {
    return r.kind == RoleKind::Domain && r.role == role;
  });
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

// The messages of one event, sent at the end of settle, with one message where several would
// carry the same news to the same teammate (issue 11; docs/communication.md, "One message for
// the same news"). Seed 003, section 4.2: "creating role-reallocation roles for several roles and
// sending all the role-reallocation roles to a capable RAP".
#include <algorithm>
#include <optional>

#include <rapteam/semantics/semantics.hpp>

namespace rapteam::proxy {

namespace {

bool same_round(const msg::AllocationPass& a, const msg::AllocationPass& b) {
  return a.plan.id == b.plan.id && a.level == b.level && a.asked == b.asked && a.round == b.round;
}

bool carries(const msg::AllocationPass& pass, const std::string& label) {
  return pass.label == label ||
         std::find(pass.also.begin(), pass.also.end(), label) != pass.also.end();
}

}  // namespace

void Semantics::flush_outbox() {
  if (outbox_.empty()) {
    return;
  }
  std::vector<std::optional<Message>> slots;
  slots.reserve(outbox_.size());
  for (Message& message : outbox_) {
    slots.emplace_back(std::move(message));
  }
  outbox_.clear();
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!slots[i]) {
      continue;
    }
    auto* pass = std::get_if<msg::AllocationPass>(&slots[i]->body);
    if (pass == nullptr) {
      continue;
    }
    const RapId to = slots[i]->to;
    // Only messages next to each other in what this event tells `to` are folded, so the order in
    // which that teammate learns things does not change (a role-accepted sent between an
    // announcement and a pass must still come before the pass). The next passes of the same
    // plan to the same teammate in the same round ride along.
    for (std::size_t j = i + 1; j < slots.size(); ++j) {
      if (!slots[j] || slots[j]->to != to) {
        continue;
      }
      const auto* later = std::get_if<msg::AllocationPass>(&slots[j]->body);
      if (later == nullptr || !later->also.empty() || !same_round(*pass, *later) ||
          carries(*pass, later->label)) {
        break;
      }
      pass->also.push_back(later->label);
      slots[j].reset();
    }
    // The pass carries the plan (with its members) and says its roles are open: a plan-established
    // of the plan, or a role-released of one of its roles by this proxy, to the same teammate just
    // before it tells it nothing more. The pass takes the place of the first of them.
    std::size_t place = i;
    for (std::size_t k = i; k-- > 0;) {
      if (!slots[k] || slots[k]->to != to) {
        continue;
      }
      const auto* established = std::get_if<msg::PlanEstablished>(&slots[k]->body);
      const auto* released = std::get_if<msg::RoleReleased>(&slots[k]->body);
      const bool same_news = (established != nullptr && established->plan.id == pass->plan.id) ||
                             (released != nullptr && released->plan == pass->plan.id &&
                              released->holder == my_id() && carries(*pass, released->label));
      if (!same_news) {
        break;
      }
      slots[k].reset();
      place = k;
    }
    if (place != i) {
      slots[place] = std::move(slots[i]);
      slots[i].reset();
    }
  }
  for (std::optional<Message>& message : slots) {
    if (message) {
      effects_.send(std::move(*message));
    }
  }
}

}  // namespace rapteam::proxy

// A RapContext that records what an adapter tells its proxy, on a simulated executor: for testing
// an adapter's own behaviour call by call, without a proxy in between.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::sdv_test {

class FakeRapContext final : public RapContext {
 public:
  struct GaveUp {
    RoleRef role;
    std::string reason;
  };

  const RapId& rap() const override { return id_; }
  TimePoint now() const override { return executor_.now(); }
  Executor& executor() override { return executor_; }
  comm::SimulatedExecutor& clock() { return executor_; }

  void observe(Belief belief) override { observed.push_back(std::move(belief)); }
  void answer(OfferId offer, bool accept) override { answers.emplace_back(offer, accept); }
  void progress(const RoleRef&, double) override {}
  void done(const RoleRef& role) override { finished.push_back(role); }
  void give_up(const RoleRef& role, std::string reason) override {
    gave_up.push_back({role, std::move(reason)});
  }
  void report_capability(std::string, double) override {}
  void report_state(std::vector<Field>) override {}
  void failed(std::string) override {}
  void assign(const RoleRef&, const RapId&) override {}
  void drop(const RoleRef&) override {}
  void decide(const std::string&, std::optional<Termination>) override {}
  std::vector<TeammateView> teammates(const RoleRef&) const override { return {}; }

  std::vector<Belief> observed;
  std::vector<std::pair<OfferId, bool>> answers;
  std::vector<RoleRef> finished;
  std::vector<GaveUp> gave_up;

 private:
  RapId id_ = "crowd";
  comm::SimulatedExecutor executor_;
};

/// A domain role needing `capability`, of plan `plan` with binding step = `step`.
inline RoleInfo decision_role(std::string capability, std::int64_t step = 1,
                              std::string plan = "Decide Direction") {
  RoleInfo role;
  role.kind = RoleKind::Domain;
  role.name = capability;
  role.capability = capability;
  role.plan_template = plan;
  role.binding = {Field{"step", Value(step)}};
  role.role = RoleRef{plan + "[step=" + std::to_string(step) + "]", capability};
  return role;
}

}  // namespace rapteam::sdv_test

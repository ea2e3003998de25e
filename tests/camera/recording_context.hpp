// A RapContext that records what an adapter tells its proxy, on a simulated executor: for testing
// the camera adapters call by call, without a proxy in between.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::camera_test {

class RecordingContext final : public RapContext {
 public:
  explicit RecordingContext(RapId id = "director") : id_(std::move(id)) {}

  const RapId& rap() const override { return id_; }
  TimePoint now() const override { return executor_.now(); }
  Executor& executor() override { return executor_; }
  comm::SimulatedExecutor& clock() { return executor_; }

  void observe(Belief belief) override { observed.push_back(std::move(belief)); }
  void answer(OfferId offer, bool accept) override { answers.emplace_back(offer, accept); }
  void progress(const RoleRef&, double) override {}
  void done(const RoleRef& role) override { finished.push_back(role); }
  void give_up(const RoleRef& role, std::string reason) override {
    gave_up.emplace_back(role, std::move(reason));
  }
  void report_capability(std::string, double) override {}
  void report_state(std::vector<Field> state) override { states.push_back(std::move(state)); }
  void failed(std::string) override {}
  void assign(const RoleRef&, const RapId&) override {}
  void drop(const RoleRef&) override {}
  void decide(const std::string&, std::optional<Termination>) override {}
  std::vector<TeammateView> teammates(const RoleRef&) const override { return {}; }

  /// The beliefs of one class, in the order observed.
  std::vector<Belief> of(const std::string& cls) const {
    std::vector<Belief> out;
    for (const Belief& b : observed) {
      if (b.cls() == cls) {
        out.push_back(b);
      }
    }
    return out;
  }

  std::vector<Belief> observed;
  std::vector<std::pair<OfferId, bool>> answers;
  std::vector<RoleRef> finished;
  std::vector<std::pair<RoleRef, std::string>> gave_up;
  std::vector<std::vector<Field>> states;

 private:
  RapId id_;
  comm::SimulatedExecutor executor_;
};

/// A domain role needing `capability` of a plan bound to `binding`.
inline RoleInfo role_with(std::string capability, Binding binding,
                          std::string plan = "Watch Fire") {
  RoleInfo role;
  role.kind = RoleKind::Domain;
  role.name = capability;
  role.capability = capability;
  role.plan_template = plan;
  role.binding = std::move(binding);
  std::string key;
  for (const Field& f : role.binding) {
    key += (key.empty() ? "" : ",") + f.name + "=" + to_text(f.value);
  }
  role.role = RoleRef{plan + "[" + key + "]", capability};
  return role;
}

/// A real-valued field of a belief (integers converted), or NaN.
inline double real(const Belief& b, const std::string& field) {
  const Value* v = b.get(field);
  if (v == nullptr) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (const auto* d = std::get_if<double>(v)) {
    return *d;
  }
  if (const auto* i = std::get_if<std::int64_t>(v)) {
    return static_cast<double>(*i);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace rapteam::camera_test

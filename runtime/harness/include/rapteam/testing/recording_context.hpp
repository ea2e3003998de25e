// A RapContext that records what an adapter tells its proxy, on a simulated executor: for testing
// an adapter's own behaviour call by call, without a proxy in between. The one fake context the
// adapters' tests share (sdv's crowd RAPs, the camera director, ...).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::testing {

class RecordingContext final : public RapContext {
 public:
  struct GaveUp {
    RoleRef role;
    std::string reason;
  };

  /// The context of the RAP `id`; its clock starts at TimePoint{}.
  explicit RecordingContext(RapId id) : id_(std::move(id)) {}

  const RapId& rap() const override { return id_; }
  TimePoint now() const override { return executor_.now(); }
  Executor& executor() override { return executor_; }
  /// The executor, to advance time by hand.
  comm::SimulatedExecutor& clock() { return executor_; }

  void observe(Belief belief) override { observed.push_back(std::move(belief)); }
  void answer(OfferId offer, bool accept) override { answers.emplace_back(offer, accept); }
  void progress(const RoleRef&, double) override {}
  void done(const RoleRef& role) override { finished.push_back(role); }
  void give_up(const RoleRef& role, std::string reason) override {
    gave_up.push_back({role, std::move(reason)});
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
  std::vector<GaveUp> gave_up;
  std::vector<std::vector<Field>> states;  ///< every report_state, in order

 private:
  RapId id_;
  comm::SimulatedExecutor executor_;
};

}  // namespace rapteam::testing

// One RAP of the simulator's side of `rapteam run --processes`: an adapter of this process (a
// unit's, the simulated chief's) attached to its proxy in another process through the RAP
// protocol (interfaces/rap-protocol.md) with the C++ client (interfaces/clients/cpp). The adapter
// sees a RapContext as in-process: its calls become requests; the proxy's offers, withdrawals,
// assignments, revocations and teammate_free become its adapter calls when the driver pumps
// them (pump()), never in the middle of another call.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <rapteam_rap/client.hpp>

#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::rescue_team::remote {

/// The protocol's shapes, client side: a role, a teammate, fields.
RoleInfo role_from_json(const nlohmann::json& j);
RoleRef role_ref_from_json(const nlohmann::json& j);
TeammateView teammate_from_json(const nlohmann::json& j);
nlohmann::json fields_to_json(const std::vector<Field>& fields);
std::vector<Field> fields_from_json(const nlohmann::json& j);
nlohmann::json role_ref_to_json(const RoleRef& role);

class RemoteContext final : public RapContext {
 public:
  /// Connects to the RAP's proxy and says hello (throws what RapClient throws); `clock` is this
  /// process's team clock, for the adapter's own timers. The adapter is attached at once and
  /// told the roles and offers the welcome lists.
  RemoteContext(std::string rap, const std::string& host, std::uint16_t port,
                const std::string& key, Executor& clock, RapAdapter& adapter);

  /// Hands every message the proxy has sent so far to the adapter; returns how many.
  std::size_t pump();
  int native_handle() { return client_.native_handle(); }
  /// Requests the proxy refused (an `error`: a progress on a role revoked meanwhile, an answer
  /// to an offer withdrawn meanwhile): the in-process proxy ignores such calls the same way.
  std::uint64_t refused() const { return refused_; }
  std::uint64_t requests() const { return requests_; }

  const RapId& rap() const override { return rap_; }
  TimePoint now() const override { return clock_.now(); }
  Executor& executor() override { return clock_; }
  void observe(Belief belief) override;
  void answer(OfferId offer, bool accept) override;
  void progress(const RoleRef& role, double fraction) override;
  void done(const RoleRef& role) override;
  void give_up(const RoleRef& role, std::string reason) override;
  void report_capability(std::string capability, double value) override;
  void report_state(std::vector<Field> state) override;
  void failed(std::string reason) override;
  void assign(const RoleRef& role, const RapId& rap) override;
  void drop(const RoleRef& role) override;
  void decide(const std::string& plan, std::optional<Termination> end) override;
  std::vector<TeammateView> teammates(const RoleRef& role) const override;

 private:
  void send(const std::string& type, nlohmann::json fields);
  void dispatch(const nlohmann::json& event);

  RapId rap_;
  Executor& clock_;
  RapAdapter& adapter_;
  // request() is a blocking exchange that does not change what the context is to the adapter;
  // teammates() is const in the contract.
  mutable rapteam_rap::RapClient client_;
  std::uint64_t refused_ = 0;
  mutable std::uint64_t requests_ = 0;
};

}  // namespace rapteam::rescue_team::remote

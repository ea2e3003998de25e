// The worked example of docs/writing-an-adapter.md: one RAP adapter, a warehouse robot, written
// against the installed rapteam package. Its proxy offers it roles (Pick, Pack); it takes what it
// can do and is free for, works on it for a while on the proxy's executor (progress, then done),
// and reports the order shipped when it finishes packing. The same adapter, on the supervisor's
// RAP, plays an allocation expert: it gives each role-allocation role to the first free teammate.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include <rapteam/interfaces/rap_adapter.hpp>
#include <rapteam/proxy/adapter_registry.hpp>

namespace warehouse {

/// The name rosters give in Adapter="...", and the parameters it reads.
inline constexpr const char* kAdapterName = "warehouse.robot";

class Robot final : public rapteam::RapAdapter {
 public:
  /// `work_seconds`: how long one role takes it (roster parameter work_seconds).
  explicit Robot(double work_seconds) : work_seconds_(work_seconds) {}

  void attach(rapteam::RapContext& context) override;
  void offer(rapteam::OfferId offer, const rapteam::RoleInfo& role) override;
  void withdraw(rapteam::OfferId offer) override;
  void assigned(const rapteam::RoleInfo& role) override;
  void revoked(const rapteam::RoleInfo& role, rapteam::RevokeReason reason) override;

  /// Roles finished so far (for the example's test).
  int finished() const { return finished_; }

 private:
  void expert(const rapteam::RoleInfo& allocation);

  rapteam::RapContext* context_ = nullptr;  // set by attach(); owned by the proxy
  double work_seconds_;
  int working_ = 0;   // domain roles held now
  int finished_ = 0;  // domain roles done
  // Incremented on every revocation: a timer started for a role that was taken away since
  // must not report that role done.
  std::uint64_t epoch_ = 0;
};

/// Registers kAdapterName, with its manifest, into `registry` (the composition root calls this).
void register_adapters(rapteam::proxy::AdapterRegistry& registry);

}  // namespace warehouse

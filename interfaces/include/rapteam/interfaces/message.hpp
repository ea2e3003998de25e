// The messages proxies exchange (seed 003: joint commitments, role allocation, capability and
// progress information). They travel as these structs, through a Transport; between processes, in
// the wire format of interfaces/wire-format.md (rapteam/wire/codec.hpp). Each message type is a
// plain struct, so a handler is an overload and a new type is a compile error wherever it is not
// handled.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <rapteam/core/belief.hpp>
#include <rapteam/core/termination.hpp>
#include <rapteam/core/time.hpp>

namespace rapteam {

/// A RAP's identity, as written in the roster; its proxy has the same name.
using RapId = std::string;

/// The input values a plan instance was created for, sorted by key name.
using Binding = std::vector<Field>;

/// A role of a plan instance, by the instance's identity and the role's label.
struct RoleRef {
  std::string plan;
  std::string label;
  friend auto operator<=>(const RoleRef&, const RoleRef&) = default;
  /// "Fight Fire[location=b3]/Primary"
  std::string str() const { return plan + "/" + label; }
};

/// What a proxy needs to take part in a plan it did not instantiate itself.
struct PlanDescriptor {
  std::string id;             ///< "Fight Fire[location=b3]": template and binding
  std::string template_name;  ///< "Fight Fire"
  Binding binding;
  std::string parent;          ///< the parent instance of a sub-plan; empty at top level
  std::vector<RapId> members;  ///< known members of the joint commitment, sorted
  TimePoint started_at{};      ///< when it was instantiated (beliefs older than this cannot end it)
  friend bool operator==(const PlanDescriptor&, const PlanDescriptor&) = default;
};

/// A RAP's capability information (seed 003, Algorithm 1: CapabilityInformation): what it can do
/// now, how loaded it is, and any state a capability model uses (position, water, ...).
struct CapabilityReport {
  RapId rap;
  std::vector<std::pair<std::string, double>> capabilities;  ///< overrides of the roster's values
  std::uint32_t load = 0;                                    ///< domain roles held
  std::uint32_t capacity = 0;                                ///< domain roles it can hold at once
  bool available = true;     ///< false once the RAP has failed or left
  std::vector<Field> state;  ///< e.g. x, y, water
  friend bool operator==(const CapabilityReport&, const CapabilityReport&) = default;
};

/// A belief with the time it was observed, as evidence travels: the receiver keeps that time, so
/// that it can tell an old fact from a new one.
struct Evidence {
  Belief belief;
  TimePoint observed_at{};
  friend bool operator==(const Evidence&, const Evidence&) = default;
};

namespace msg {

/// establishJointCommitment (Algorithm 1, line 6): the plan exists and the receiver may join it.
struct PlanEstablished {
  PlanDescriptor plan;
  friend bool operator==(const PlanEstablished&, const PlanEstablished&) = default;
};

/// endJointCommitment (Algorithm 1, line 9): the plan ended. `told` lists every proxy the
/// message has been sent to, so that relays reach each member once.
struct PlanEnded {
  std::string plan;
  Termination how = Termination::Achieved;
  std::vector<RapId> told;
  std::vector<Evidence> evidence;  ///< what made the postcondition hold (STEAM: say why)
  friend bool operator==(const PlanEnded&, const PlanEnded&) = default;
};

/// Algorithm 3, line 12: responsibility for a role-allocation role of `level` (1 allocates the
/// domain role `label`; 2 allocates that allocation; ...) passes to the receiver.
struct AllocationPass {
  PlanDescriptor plan;
  std::string label;
  std::uint32_t level = 1;
  std::vector<RapId> asked;  ///< asked(r) at this level, in the order asked
  std::uint32_t round = 0;  ///< maxAsked = infinite: how many times the capable RAPs were all asked
  /// Further roles of the same plan passed to the receiver at the same moment, at the same level
  /// with the same `asked` and `round`: each is handled as if passed alone, after `label`
  /// (docs/communication.md, "One message for the same news"). Usually empty.
  std::vector<std::string> also;
  friend bool operator==(const AllocationPass&, const AllocationPass&) = default;
};

/// A RAP took a role. Sent to the plan's members; relayed, like PlanEnded, to members the sender
/// did not know. `at` and `holder` decide conflicts when two RAPs took the same role.
struct RoleAccepted {
  std::string plan;
  std::string label;
  RapId holder;
  TimePoint at{};
  std::vector<RapId> told;
  friend bool operator==(const RoleAccepted&, const RoleAccepted&) = default;
};

/// A RAP gave a role up (rejected it later, failed, left, was displaced by a more important
/// role). Its proxy reallocates the role; the members only learn that the role is open again.
struct RoleReleased {
  std::string plan;
  std::string label;
  RapId holder;
  std::string reason;
  friend bool operator==(const RoleReleased&, const RoleReleased&) = default;
};

/// An allocation expert performed a role-allocation role: the receiver's RAP now has the role
/// (Algorithm 2, line 10, "new role"), whether or not it was free.
struct RoleAssigned {
  PlanDescriptor plan;
  std::string label;
  RapId assigner;
  friend bool operator==(const RoleAssigned&, const RoleAssigned&) = default;
};

/// The receiver of a RoleAssigned could not take the role (its RAP failed, or the role is not one
/// it can do at all); the assigner chooses again.
struct AssignmentRefused {
  std::string plan;
  std::string label;
  RapId rap;
  std::string reason;
  friend bool operator==(const AssignmentRefused&, const AssignmentRefused&) = default;
};

/// CapabilityInformation (Algorithm 1, line 2), sent when communicate? says so.
struct CapabilityInfo {
  CapabilityReport report;
  friend bool operator==(const CapabilityInfo&, const CapabilityInfo&) = default;
};

/// RoleProgress (Algorithm 1, line 2), sent when communicate? says so; `done` is always sent,
/// since a sequence constraint waits for it.
struct RoleProgress {
  std::string plan;
  std::string label;
  RapId holder;
  double progress = 0.0;
  bool done = false;
  friend bool operator==(const RoleProgress&, const RoleProgress&) = default;
};

/// A time-limited plan's meta-reasoning question was answered (continue, or end it).
struct PlanDecision {
  std::string plan;
  std::optional<Termination> end;  ///< empty: go on (the time limit starts again); set: end it
  RapId decider;
  friend bool operator==(const PlanDecision&, const PlanDecision&) = default;
};

}  // namespace msg

using MessageBody =
    std::variant<msg::PlanEstablished, msg::PlanEnded, msg::AllocationPass, msg::RoleAccepted,
                 msg::RoleReleased, msg::RoleAssigned, msg::AssignmentRefused, msg::CapabilityInfo,
                 msg::RoleProgress, msg::PlanDecision>;

/// The message types, in the order of MessageBody's alternatives.
enum class MessageType : std::uint8_t {
  PlanEstablished,
  PlanEnded,
  AllocationPass,
  RoleAccepted,
  RoleReleased,
  RoleAssigned,
  AssignmentRefused,
  CapabilityInfo,
  RoleProgress,
  PlanDecision,
};
inline constexpr std::size_t kMessageTypeCount = std::variant_size_v<MessageBody>;

/// The wire names of the message types ("plan-established", ...).
inline std::string_view to_string(MessageType t) {
  static constexpr std::array<std::string_view, kMessageTypeCount> names = {
      "plan-established", "plan-ended",    "allocation-pass",    "role-accepted",
      "role-released",    "role-assigned", "assignment-refused", "capability-info",
      "role-progress",    "plan-decision"};
  return names[static_cast<std::size_t>(t)];
}

struct Message {
  RapId from;
  RapId to;
  MessageBody body;

  MessageType type() const { return static_cast<MessageType>(body.index()); }
  friend bool operator==(const Message&, const Message&) = default;
};

}  // namespace rapteam

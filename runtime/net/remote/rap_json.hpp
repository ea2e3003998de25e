// The RAP protocol's shapes (interfaces/rap-protocol.md, "Messages") to and from the contract's
// types: roles, role references, beliefs, fields, teammates. Readers throw BadMessage with the
// sentence an `error` reply carries.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::net::remote {

/// A message that is JSON but not what its type needs: answered by an `error` with what().
struct BadMessage : std::runtime_error {
  using std::runtime_error::runtime_error;
};

nlohmann::json to_json(const RoleRef& role);
nlohmann::json to_json(const RoleInfo& role);
nlohmann::json to_json(const TeammateView& mate);
nlohmann::json fields_to_json(const std::vector<Field>& fields);
/// "plan-ended", "reassigned", "withdrawn", "filled", "partner-lost".
std::string revoke_reason_name(RevokeReason reason);

/// The field `key` of `message`, of the type asked for, or BadMessage naming it.
const std::string& string_field(const nlohmann::json& message, const char* key);
bool bool_field(const nlohmann::json& message, const char* key);
double number_field(const nlohmann::json& message, const char* key);
std::uint64_t unsigned_field(const nlohmann::json& message, const char* key);
RoleRef role_field(const nlohmann::json& message, const char* key);
std::vector<Field> fields_field(const nlohmann::json& message, const char* key);
Belief belief_field(const nlohmann::json& message, const char* key);

}  // namespace rapteam::net::remote

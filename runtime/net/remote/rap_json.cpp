#include "rap_json.hpp"

#include <limits>

namespace rapteam::net::remote {

using json = nlohmann::json;

namespace {

const char* kind_name(RoleKind kind) {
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

json value_to_json(const Value& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

const json& member(const json& message, const char* key) {
  const auto it = message.find(key);
  if (it == message.end()) {
    throw BadMessage(std::string("the field '") + key + "' is missing");
  }
  return *it;
}

[[noreturn]] void wrong(const char* key, const char* expected) {
  throw BadMessage(std::string("the field '") + key + "' must be " + expected);
}

}  // namespace

json to_json(const RoleRef& role) {
  return {{"plan", role.plan}, {"label", role.label}};
}

json to_json(const RoleInfo& role) {
  return {{"kind", kind_name(role.kind)},
          {"plan", role.role.plan},
          {"label", role.role.label},
          {"name", role.name},
          {"capability", role.capability},
          {"priority", role.priority},
          {"template", role.plan_template},
          {"binding", fields_to_json(role.binding)},
          {"level", role.level}};
}

json to_json(const TeammateView& mate) {
  json roles = json::array();
  for (const RoleRef& r : mate.roles) {
    roles.push_back(to_json(r));
  }
  return {{"id", mate.id},
          {"kind", mate.kind},
          {"capability", mate.capability},
          {"load", mate.load},
          {"capacity", mate.capacity},
          {"available", mate.available},
          {"roles", roles},
          {"state", fields_to_json(mate.state)}};
}

json fields_to_json(const std::vector<Field>& fields) {
  json out = json::object();
  for (const Field& f : fields) {
    out[f.name] = value_to_json(f.value);
  }
  return out;
}

std::string revoke_reason_name(RevokeReason reason) {
  switch (reason) {
    case RevokeReason::PlanEnded:
      return "plan-ended";
    case RevokeReason::Reassigned:
      return "reassigned";
    case RevokeReason::Withdrawn:
      return "withdrawn";
    case RevokeReason::Filled:
      return "filled";
    case RevokeReason::PartnerLost:
      return "partner-lost";
  }
  return "withdrawn";
}

const std::string& string_field(const json& message, const char* key) {
  const json& v = member(message, key);
  if (!v.is_string()) {
    wrong(key, "a string");
  }
  return v.get_ref<const std::string&>();
}

bool bool_field(const json& message, const char* key) {
  const json& v = member(message, key);
  if (!v.is_boolean()) {
    wrong(key, "true or false");
  }
  return v.get<bool>();
}

double number_field(const json& message, const char* key) {
  const json& v = member(message, key);
  if (!v.is_number()) {
    wrong(key, "a number");
  }
  return v.get<double>();
}

std::uint64_t unsigned_field(const json& message, const char* key) {
  const json& v = member(message, key);
  if (!v.is_number_integer() ||
      (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() < 0)) {
    wrong(key, "an integer of 0 or more");
  }
  return v.get<std::uint64_t>();
}

RoleRef role_field(const json& message, const char* key) {
  const json& v = member(message, key);
  if (!v.is_object()) {
    wrong(key, "a role reference, {\"plan\": ..., \"label\": ...}");
  }
  return RoleRef{string_field(v, "plan"), string_field(v, "label")};
}

std::vector<Field> fields_field(const json& message, const char* key) {
  const json& v = member(message, key);
  if (!v.is_object()) {
    wrong(key, "an object of fields, {NAME: VALUE}");
  }
  std::vector<Field> out;
  for (const auto& [name, value] : v.items()) {
    Field f{name, Value(false)};
    if (value.is_boolean()) {
      f.value = value.get<bool>();
    } else if (value.is_number_unsigned()) {
      if (value.get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
        throw BadMessage("the field value '" + name + "' is an integer beyond 64 bits signed");
      }
      f.value = static_cast<std::int64_t>(value.get<std::uint64_t>());
    } else if (value.is_number_integer()) {
      f.value = value.get<std::int64_t>();
    } else if (value.is_number_float()) {
      f.value = value.get<double>();
    } else if (value.is_string()) {
      f.value = value.get<std::string>();
    } else {
      throw BadMessage("the field value '" + name +
                       "' must be a bool, an integer, a real or a string");
    }
    out.push_back(std::move(f));
  }
  return out;
}

Belief belief_field(const json& message, const char* key) {
  const json& v = member(message, key);
  if (!v.is_object()) {
    wrong(key, "a belief, {\"class\": ..., \"id\": ..., \"fields\": {...}}");
  }
  Belief b(string_field(v, "class"), string_field(v, "id"));
  if (v.contains("fields")) {
    for (Field& f : fields_field(v, "fields")) {
      b.set(std::move(f.name), std::move(f.value));
    }
  }
  return b;
}

}  // namespace rapteam::net::remote

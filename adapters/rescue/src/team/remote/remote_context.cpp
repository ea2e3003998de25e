#include "remote_context.hpp"

#include <stdexcept>

namespace rapteam::rescue_team::remote {

using nlohmann::json;

namespace {

Value value_from_json(const json& v) {
  if (v.is_boolean()) {
    return v.get<bool>();
  }
  if (v.is_number_integer()) {
    return v.get<std::int64_t>();
  }
  if (v.is_number()) {
    return v.get<double>();
  }
  if (v.is_string()) {
    return v.get<std::string>();
  }
  throw std::invalid_argument("a field that is not a bool, a number or a string");
}

json value_to_json(const Value& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

RoleKind kind_from(const std::string& name) {
  if (name == "allocation") {
    return RoleKind::Allocation;
  }
  if (name == "meta-reasoning") {
    return RoleKind::MetaReasoning;
  }
  return RoleKind::Domain;
}

RevokeReason reason_from(const std::string& name) {
  if (name == "plan-ended") {
    return RevokeReason::PlanEnded;
  }
  if (name == "reassigned") {
    return RevokeReason::Reassigned;
  }
  if (name == "filled") {
    return RevokeReason::Filled;
  }
  if (name == "partner-lost") {
    return RevokeReason::PartnerLost;
  }
  return RevokeReason::Withdrawn;
}

}  // namespace

std::vector<Field> fields_from_json(const json& j) {
  std::vector<Field> out;
  for (const auto& [name, value] : j.items()) {
    out.push_back(Field{name, value_from_json(value)});
  }
  return out;
}

json fields_to_json(const std::vector<Field>& fields) {
  json out = json::object();
  for (const auto& f : fields) {
    out[f.name] = value_to_json(f.value);
  }
  return out;
}

RoleRef role_ref_from_json(const json& j) {
  return RoleRef{j.at("plan").get<std::string>(), j.at("label").get<std::string>()};
}

json role_ref_to_json(const RoleRef& role) {
  return {{"plan", role.plan}, {"label", role.label}};
}

RoleInfo role_from_json(const json& j) {
  RoleInfo r;
  r.kind = kind_from(j.value("kind", "domain"));
  r.role = role_ref_from_json(j);
  r.name = j.value("name", "");
  r.capability = j.value("capability", "");
  r.priority = j.value("priority", 0.5);
  r.plan_template = j.value("template", "");
  r.binding = fields_from_json(j.value("binding", json::object()));
  r.level = j.value("level", 0u);
  return r;
}

TeammateView teammate_from_json(const json& j) {
  TeammateView t;
  t.id = j.at("id").get<std::string>();
  t.kind = j.value("kind", "");
  t.capability = j.value("capability", 0.0);
  t.load = j.value("load", 0u);
  t.capacity = j.value("capacity", 0u);
  t.available = j.value("available", true);
  for (const auto& r : j.value("roles", json::array())) {
    t.roles.push_back(role_ref_from_json(r));
  }
  t.state = fields_from_json(j.value("state", json::object()));
  return t;
}

RemoteContext::RemoteContext(std::string rap, const std::string& host, std::uint16_t port,
                             const std::string& key, Executor& clock, RapAdapter& adapter)
    : rap_(std::move(rap)), clock_(clock), adapter_(adapter), client_(host, port, rap_, key) {
  adapter_.attach(*this);
  const json& welcome = client_.welcome();
  for (const auto& role : welcome.value("roles", json::array())) {
    adapter_.assigned(role_from_json(role));
  }
  for (const auto& offer : welcome.value("offers", json::array())) {
    adapter_.offer(offer.at("offer").get<OfferId>(), role_from_json(offer.at("role")));
  }
}

std::size_t RemoteContext::pump() {
  std::size_t n = 0;
  while (auto event = client_.try_next_event()) {
    dispatch(*event);
    ++n;
  }
  return n;
}

void RemoteContext::dispatch(const json& e) {
  const std::string type = e.value("type", "");
  if (type == "offer") {
    adapter_.offer(e.at("offer").get<OfferId>(), role_from_json(e.at("role")));
  } else if (type == "withdraw") {
    adapter_.withdraw(e.at("offer").get<OfferId>());
  } else if (type == "assigned") {
    adapter_.assigned(role_from_json(e.at("role")));
  } else if (type == "revoked") {
    adapter_.revoked(role_from_json(e.at("role")), reason_from(e.value("reason", "")));
  } else if (type == "teammate_free") {
    std::vector<RoleRef> roles;
    for (const auto& r : e.value("roles", json::array())) {
      roles.push_back(role_ref_from_json(r));
    }
    adapter_.teammate_free(e.at("teammate").get<std::string>(), roles);
  }
}

void RemoteContext::send(const std::string& type, json fields) {
  ++requests_;
  try {
    client_.request(type, std::move(fields));
  } catch (const rapteam_rap::ProtocolError&) {
    ++refused_;
  }
}

void RemoteContext::observe(Belief belief) {
  send("observe", {{"belief",
                    {{"class", belief.cls()},
                     {"id", belief.id()},
                     {"fields", fields_to_json(belief.fields())}}}});
}

void RemoteContext::answer(OfferId offer, bool accept) {
  send("answer", {{"offer", offer}, {"accept", accept}});
}

void RemoteContext::progress(const RoleRef& role, double fraction) {
  send("progress", {{"role", role_ref_to_json(role)}, {"fraction", fraction}});
}

void RemoteContext::done(const RoleRef& role) {
  send("done", {{"role", role_ref_to_json(role)}});
}

void RemoteContext::give_up(const RoleRef& role, std::string reason) {
  send("give_up", {{"role", role_ref_to_json(role)}, {"reason", std::move(reason)}});
}

void RemoteContext::report_capability(std::string capability, double value) {
  send("capability", {{"capability", std::move(capability)}, {"value", value}});
}

void RemoteContext::report_state(std::vector<Field> state) {
  send("state", {{"fields", fields_to_json(state)}});
}

void RemoteContext::failed(std::string reason) {
  send("failed", {{"reason", std::move(reason)}});
}

void RemoteContext::assign(const RoleRef& role, const RapId& rap) {
  send("assign", {{"role", role_ref_to_json(role)}, {"rap", rap}});
}

void RemoteContext::drop(const RoleRef& role) {
  send("drop", {{"role", role_ref_to_json(role)}});
}

void RemoteContext::decide(const std::string& plan, std::optional<Termination> end) {
  send("decide", {{"plan", plan}, {"end", end ? json(std::string(to_string(*end))) : json()}});
}

std::vector<TeammateView> RemoteContext::teammates(const RoleRef& role) const {
  ++requests_;
  std::vector<TeammateView> out;
  try {
    const json reply = client_.request("teammates", {{"role", role_ref_to_json(role)}});
    for (const auto& t : reply.value("teammates", json::array())) {
      out.push_back(teammate_from_json(t));
    }
  } catch (const rapteam_rap::ProtocolError&) {
    // Nobody to show: the chief holds the task.
  }
  return out;
}

}  // namespace rapteam::rescue_team::remote

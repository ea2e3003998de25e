#include <type_traits>

#include "message_codec.hpp"

namespace rapteam::wire::detail {
namespace {

using json = nlohmann::json;

json value_json(const Value& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

json time_json(TimePoint t) {
  return json(static_cast<std::int64_t>(t.time_since_epoch().count()));
}

json fields_json(const std::vector<Field>& fields) {
  json out = json::array();
  for (const Field& f : fields) {
    out.push_back(json::array({f.name, value_json(f.value)}));
  }
  return out;
}

json texts_json(const std::vector<std::string>& texts) {
  return json(texts);
}

json plan_json(const PlanDescriptor& p) {
  return json{{"id", p.id},
              {"template", p.template_name},
              {"binding", fields_json(p.binding)},
              {"parent", p.parent},
              {"members", texts_json(p.members)},
              {"started_at", time_json(p.started_at)}};
}

json evidence_json(const std::vector<Evidence>& evidence) {
  json out = json::array();
  for (const Evidence& e : evidence) {
    out.push_back(json{{"belief", json{{"class", e.belief.cls()},
                                       {"id", e.belief.id()},
                                       {"fields", fields_json(e.belief.fields())}}},
                       {"observed_at", time_json(e.observed_at)}});
  }
  return out;
}

json report_json(const CapabilityReport& r) {
  json capabilities = json::array();
  for (const auto& [name, value] : r.capabilities) {
    capabilities.push_back(json::array({name, value}));
  }
  return json{{"rap", r.rap},
              {"capabilities", std::move(capabilities)},
              {"load", r.load},
              {"capacity", r.capacity},
              {"available", r.available},
              {"state", fields_json(r.state)}};
}

struct Fields {
  json operator()(const msg::PlanEstablished& m) const { return {{"plan", plan_json(m.plan)}}; }
  json operator()(const msg::PlanEnded& m) const {
    return {{"plan", m.plan},
            {"how", to_string(m.how)},
            {"told", texts_json(m.told)},
            {"evidence", evidence_json(m.evidence)}};
  }
  json operator()(const msg::AllocationPass& m) const {
    json out{{"plan", plan_json(m.plan)},
             {"label", m.label},
             {"level", m.level},
             {"asked", texts_json(m.asked)},
             {"round", m.round}};
    if (!m.also.empty()) {  // absent: the pass carries one role
      out["also"] = texts_json(m.also);
    }
    return out;
  }
  json operator()(const msg::RoleAccepted& m) const {
    return {{"plan", m.plan},
            {"label", m.label},
            {"holder", m.holder},
            {"at", time_json(m.at)},
            {"told", texts_json(m.told)}};
  }
  json operator()(const msg::RoleReleased& m) const {
    return {{"plan", m.plan}, {"label", m.label}, {"holder", m.holder}, {"reason", m.reason}};
  }
  json operator()(const msg::RoleAssigned& m) const {
    return {{"plan", plan_json(m.plan)}, {"label", m.label}, {"assigner", m.assigner}};
  }
  json operator()(const msg::AssignmentRefused& m) const {
    return {{"plan", m.plan}, {"label", m.label}, {"rap", m.rap}, {"reason", m.reason}};
  }
  json operator()(const msg::CapabilityInfo& m) const {
    return {{"report", report_json(m.report)}};
  }
  json operator()(const msg::RoleProgress& m) const {
    return {{"plan", m.plan},
            {"label", m.label},
            {"holder", m.holder},
            {"progress", m.progress},
            {"done", m.done}};
  }
  json operator()(const msg::PlanDecision& m) const {
    json out{{"plan", m.plan}, {"decider", m.decider}};
    if (m.end) {  // absent: go on
      out["end"] = to_string(*m.end);
    }
    return out;
  }
};

}  // namespace

json message_to_json(const MessageBody& body) {
  json out = std::visit(Fields{}, body);
  out["type"] = to_string(static_cast<MessageType>(body.index()));
  return out;
}

}  // namespace rapteam::wire::detail

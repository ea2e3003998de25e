#include <array>
#include <string_view>

#include <rapteam/core/did_you_mean.hpp>
#include <rapteam/wire/frame.hpp>

#include "message_codec.hpp"
#include "reader.hpp"

namespace rapteam::wire::detail {
namespace {

PlanDescriptor plan_at(const json& doc, const std::string& path) {
  MapReader r(doc, path);
  PlanDescriptor p;
  p.id = r.text("id");
  p.template_name = r.text("template");
  p.binding = r.fields("binding");
  p.parent = r.text("parent");
  p.members = r.texts("members");
  p.started_at = r.time("started_at");
  r.done();
  return p;
}

std::vector<Evidence> evidence_at(const json& doc, const std::string& path) {
  const json::array_t& items = array_at(doc, path);
  std::vector<Evidence> out;
  out.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::string at = path + "[" + std::to_string(i) + "]";
    MapReader e(items[i], at);
    MapReader b(e.required("belief"), e.path("belief"));
    Belief belief(b.text("class"), b.text("id"));
    std::vector<Field> fields = b.fields("fields");
    for (Field& f : fields) {
      if (belief.get(f.name) != nullptr) {
        fail_at(b.path("fields"), "the field \"" + f.name + "\" twice");
      }
      belief.set(std::move(f.name), std::move(f.value));
    }
    b.done();
    TimePoint observed_at = e.time("observed_at");
    e.done();
    out.push_back(Evidence{std::move(belief), observed_at});
  }
  return out;
}

CapabilityReport report_at(const json& doc, const std::string& path) {
  MapReader r(doc, path);
  CapabilityReport c;
  c.rap = r.text("rap");
  const json::array_t& caps = array_at(r.required("capabilities"), r.path("capabilities"));
  for (std::size_t i = 0; i < caps.size(); ++i) {
    std::string at = r.path("capabilities") + "[" + std::to_string(i) + "]";
    if (!caps[i].is_array() || caps[i].size() != 2) {
      fail_at(at, "expected a [name, number] pair, found " + std::string(describe(caps[i])));
    }
    c.capabilities.emplace_back(text_at(caps[i][0], at + "[0]"), real_at(caps[i][1], at + "[1]"));
  }
  c.load = r.u32("load");
  c.capacity = r.u32("capacity");
  c.available = r.boolean("available");
  c.state = r.fields("state");
  r.done();
  return c;
}

MessageBody body_of(MessageType type, MapReader& r) {
  switch (type) {
    case MessageType::PlanEstablished:
      return msg::PlanEstablished{plan_at(r.required("plan"), r.path("plan"))};
    case MessageType::PlanEnded: {
      msg::PlanEnded m;
      m.plan = r.text("plan");
      m.how = termination_at(r.required("how"), r.path("how"));
      m.told = r.texts("told");
      m.evidence = evidence_at(r.required("evidence"), r.path("evidence"));
      return m;
    }
    case MessageType::AllocationPass: {
      msg::AllocationPass m;
      m.plan = plan_at(r.required("plan"), r.path("plan"));
      m.label = r.text("label");
      m.level = r.u32("level");
      m.asked = r.texts("asked");
      m.round = r.u32("round");
      if (const json* also = r.optional("also")) {
        m.also = texts_at(*also, r.path("also"));
      }
      return m;
    }
    case MessageType::RoleAccepted: {
      msg::RoleAccepted m;
      m.plan = r.text("plan");
      m.label = r.text("label");
      m.holder = r.text("holder");
      m.at = r.time("at");
      m.told = r.texts("told");
      return m;
    }
    case MessageType::RoleReleased:
      return msg::RoleReleased{r.text("plan"), r.text("label"), r.text("holder"), r.text("reason")};
    case MessageType::RoleAssigned: {
      msg::RoleAssigned m;
      m.plan = plan_at(r.required("plan"), r.path("plan"));
      m.label = r.text("label");
      m.assigner = r.text("assigner");
      return m;
    }
    case MessageType::AssignmentRefused:
      return msg::AssignmentRefused{r.text("plan"), r.text("label"), r.text("rap"),
                                    r.text("reason")};
    case MessageType::CapabilityInfo:
      return msg::CapabilityInfo{report_at(r.required("report"), r.path("report"))};
    case MessageType::RoleProgress: {
      msg::RoleProgress m;
      m.plan = r.text("plan");
      m.label = r.text("label");
      m.holder = r.text("holder");
      m.progress = r.real("progress");
      m.done = r.boolean("done");
      return m;
    }
    case MessageType::PlanDecision: {
      msg::PlanDecision m;
      m.plan = r.text("plan");
      if (const json* end = r.optional("end")) {
        m.end = termination_at(*end, r.path("end"));
      }
      m.decider = r.text("decider");
      return m;
    }
  }
  fail_at(r.path("type"), "unknown message type");
}

}  // namespace

MessageBody message_from_json(const json& doc, const std::string& path) {
  MapReader r(doc, path);
  std::string name = text_at(r.required("type"), r.path("type"));
  std::vector<std::string_view> names;
  for (std::size_t t = 0; t < kMessageTypeCount; ++t) {
    names.push_back(to_string(static_cast<MessageType>(t)));
    if (names.back() == name) {
      MessageBody body = body_of(static_cast<MessageType>(t), r);
      r.done();
      return body;
    }
  }
  auto hint = did_you_mean(name, names);
  fail_at(r.path("type"), "unknown message type \"" + name + "\"" +
                              (hint ? "; did you mean \"" + *hint + "\"?" : std::string()));
}

}  // namespace rapteam::wire::detail

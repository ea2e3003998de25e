#include "event_codec.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include <rapteam/wire/codec.hpp>

namespace rapteam::journal {

namespace {

using nlohmann::json;

// Belief values keep their type: JSON tells integers from reals (nlohmann writes 3.0 as "3.0").
json value_json(const Value& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

Value json_value(const json& j) {
  if (j.is_boolean()) {
    return j.get<bool>();
  }
  if (j.is_number_integer()) {
    return j.get<std::int64_t>();
  }
  if (j.is_number_float()) {
    return j.get<double>();
  }
  if (j.is_string()) {
    return j.get<std::string>();
  }
  throw std::runtime_error("a field value is not a bool, number or string");
}

json fields_json(const std::vector<Field>& fields) {
  json out = json::array();
  for (const Field& f : fields) {
    out.push_back(json::array({f.name, value_json(f.value)}));
  }
  return out;
}

std::vector<Field> json_fields(const json& j) {
  std::vector<Field> out;
  for (const json& f : j) {
    out.push_back(Field{f.at(0).get<std::string>(), json_value(f.at(1))});
  }
  return out;
}

// A message through the wire codec, as a Data frame, then read as JSON.
json message_json(const Message& m) {
  wire::Frame frame;
  frame.kind = wire::FrameKind::Data;
  frame.from = m.from;
  frame.to = m.to;
  frame.incarnation = 1;
  frame.seq = 1;
  frame.message = m;
  const std::string bytes = wire::encode(frame);
  return json::from_cbor(bytes);
}

Message json_message(const json& j) {
  const std::vector<std::uint8_t> bytes = json::to_cbor(j);
  wire::Frame frame =
      wire::decode(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  if (!frame.message) {
    throw std::runtime_error("a message frame carries no message");
  }
  return std::move(*frame.message);
}

const char* origin_name(state::Origin o) {
  switch (o) {
    case state::Origin::Rap:
      return "rap";
    case state::Origin::Peer:
      return "peer";
    case state::Origin::Self:
      return "self";
  }
  return "rap";
}

state::Origin origin_of(const std::string& name) {
  if (name == "peer") {
    return state::Origin::Peer;
  }
  if (name == "self") {
    return state::Origin::Self;
  }
  if (name == "rap") {
    return state::Origin::Rap;
  }
  throw std::runtime_error(fmt::format("unknown belief origin '{}'", name));
}

}  // namespace

std::string encode_payload(const proxy::Event& e) {
  using Kind = proxy::Event::Kind;
  json j = json::object();
  switch (e.kind) {
    case Kind::Message:
      j["message"] = message_json(*e.message);
      break;
    case Kind::PeerFailed:
    case Kind::PeerBack:
      j["peer"] = e.peer;
      break;
    case Kind::Observation:
    case Kind::Injected:
      j["belief"] = {{"class", e.belief.cls()},
                     {"id", e.belief.id()},
                     {"fields", fields_json(e.belief.fields())}};
      if (e.kind == Kind::Injected) {
        j["origin"] = origin_name(e.origin);
      }
      break;
    case Kind::Answer:
      j["offer"] = e.offer;
      j["accept"] = e.accept;
      break;
    case Kind::Progress:
      j["role"] = {e.role.plan, e.role.label};
      j["value"] = e.value;
      break;
    case Kind::Done:
    case Kind::Drop:
      j["role"] = {e.role.plan, e.role.label};
      break;
    case Kind::GiveUp:
      j["role"] = {e.role.plan, e.role.label};
      j["text"] = e.text;
      break;
    case Kind::Capability:
      j["text"] = e.text;
      j["value"] = e.value;
      break;
    case Kind::State:
      j["fields"] = fields_json(e.fields);
      break;
    case Kind::RapFailed:
    case Kind::Leave:
      j["text"] = e.text;
      break;
    case Kind::Assign:
      j["role"] = {e.role.plan, e.role.label};
      j["peer"] = e.peer;
      break;
    case Kind::Decide:
      j["text"] = e.text;
      if (e.end) {
        j["end"] = std::string(to_string(*e.end));
      }
      break;
    case Kind::Timer:
      j["timer"] = e.timer;
      break;
  }
  return j.dump();
}

proxy::Event decode_event(std::string_view kind, std::int64_t at_us, std::string_view payload) {
  using Kind = proxy::Event::Kind;
  const auto k = proxy::event_kind(kind);
  if (!k) {
    throw std::runtime_error(fmt::format("unknown input kind '{}'", kind));
  }
  proxy::Event e;
  e.kind = *k;
  e.at = TimePoint(std::chrono::microseconds(at_us));
  try {
    const json j = json::parse(payload);
    if (j.contains("message")) {
      e.message = json_message(j.at("message"));
    } else if (e.kind == Kind::Message) {
      throw std::runtime_error("no message");
    }
    if (j.contains("peer")) {
      e.peer = j.at("peer").get<std::string>();
    }
    if (j.contains("belief")) {
      const json& b = j.at("belief");
      e.belief = Belief(b.at("class").get<std::string>(), b.at("id").get<std::string>());
      for (Field& f : json_fields(b.at("fields"))) {
        e.belief.set(std::move(f.name), std::move(f.value));
      }
    }
    if (j.contains("origin")) {
      e.origin = origin_of(j.at("origin").get<std::string>());
    }
    if (j.contains("offer")) {
      e.offer = j.at("offer").get<OfferId>();
    }
    if (j.contains("accept")) {
      e.accept = j.at("accept").get<bool>();
    }
    if (j.contains("role")) {
      e.role =
          RoleRef{j.at("role").at(0).get<std::string>(), j.at("role").at(1).get<std::string>()};
    }
    if (j.contains("value")) {
      e.value = j.at("value").get<double>();
    }
    if (j.contains("text")) {
      e.text = j.at("text").get<std::string>();
    }
    if (j.contains("fields")) {
      e.fields = json_fields(j.at("fields"));
    }
    if (j.contains("end")) {
      e.end = parse_termination(j.at("end").get<std::string>());
      if (!e.end) {
        throw std::runtime_error("unknown termination");
      }
    }
    if (j.contains("timer")) {
      e.timer = j.at("timer").get<std::uint64_t>();
    }
  } catch (const std::exception& error) {
    throw std::runtime_error(
        fmt::format("a '{}' input that does not decode: {}", kind, error.what()));
  }
  return e;
}

std::string encode_messages(const std::vector<Message>& messages) {
  json out = json::array();
  for (const Message& m : messages) {
    out.push_back(message_json(m));
  }
  return out.dump();
}

std::vector<Message> decode_messages(std::string_view text) {
  std::vector<Message> out;
  for (const json& m : json::parse(text)) {
    out.push_back(json_message(m));
  }
  return out;
}

}  // namespace rapteam::journal

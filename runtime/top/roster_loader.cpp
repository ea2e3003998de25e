// load_roster: parse and validate against roster.xsd, then read teams and RAPs and check what a
// schema cannot: unique names, known teams, MaxAsked's forms.
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include <rapteam/top/loader.hpp>
#include <rapteam/xml/attributes.hpp>
#include <rapteam/xml/parser.hpp>

#include "schemas.hpp"

namespace rapteam::top {

namespace {

using xml::AttributeReader;
using xml::Element;
using xml::Need;

std::string maybe(const std::optional<std::string>& s) {
  return s.value_or(std::string());
}

class RosterReader {
 public:
  explicit RosterReader(std::vector<Diagnostic>& errors) : errors_(errors) {}

  std::optional<Roster> read(const xml::Document& document) {
    const std::size_t before = errors_.size();
    const Element& root = document.root;
    if (root.name != "Roster") {
      errors_.push_back({root.where, fmt::format("expected <Roster>, found <{}>", root.name)});
      return std::nullopt;
    }
    AttributeReader(root, errors_).reject_unread();
    for (const Element& e : root.children) {
      if (e.name == "Team") {
        team(e);
      }
    }
    for (const Element& e : root.children) {
      if (e.name == "Rap") {
        rap(e);
      }
    }
    for (const Element& e : root.children) {
      if (e.name == "Broker") {
        broker(e);
      }
    }
    check_endpoints();
    if (root.first_child("Team") == nullptr) {
      errors_.push_back({root.where,
                         "the roster has no <Team Name=\"...\"/>; plans are written "
                         "for a team, and every RAP belongs to one"});
    }
    if (root.first_child("Rap") == nullptr) {
      errors_.push_back({root.where, "the roster has no <Rap>: a team needs members"});
    }
    if (errors_.size() != before) {
      return std::nullopt;
    }
    return Roster(std::move(teams_), std::move(raps_), std::move(broker_));
  }

 private:
  /// A file named in the roster: relative paths are taken from the roster file's folder, so a
  /// roster and its keys move together (text loaded from memory keeps the path as written).
  static std::string beside_roster(const SourceLocation& where, const std::string& file) {
    const std::filesystem::path path(file);
    if (path.is_absolute() || where.file.empty() || where.file.front() == '<') {
      return file;
    }
    return (std::filesystem::path(where.file).parent_path() / path).lexically_normal().string();
  }

  void broker(const Element& e) {
    if (broker_where_) {
      errors_.push_back({e.where, fmt::format("a second <Broker> (the first is at {}); a team "
                                              "talks through one broker",
                                              broker_where_->str())});
      return;
    }
    broker_where_ = e.where;
    AttributeReader a(e, errors_);
    BrokerSpec b;
    b.where = e.where;
    b.host = a.string("Host").value_or(b.host);
    if (const auto port = a.integer("Port", {.min = 1, .max = 65535})) {
      b.port = static_cast<std::uint16_t>(*port);
    }
    if (const auto prefix = a.string("Prefix")) {
      // The prefix is the start of every inbox topic: a wildcard or an empty level in it would
      // make a proxy's subscription match other inboxes, or none.
      const bool empty_level = prefix->empty() || prefix->front() == '/' || prefix->back() == '/' ||
                               prefix->find("//") != std::string::npos;
      if (empty_level || prefix->find_first_of("+#") != std::string::npos) {
        errors_.push_back(
            {e.attribute("Prefix")->value_where,
             fmt::format("attribute 'Prefix' of <Broker> must be MQTT topic levels without "
                         "wildcards ('+', '#') or empty levels, such as \"rapteam/response\"; "
                         "found '{}'",
                         *prefix)});
      } else {
        b.prefix = *prefix;
      }
    }
    if (const auto ca = a.string("CaFile")) {
      b.ca_file = beside_roster(e.where, *ca);
    }
    a.reject_unread();
    if (a.ok()) {
      broker_ = std::move(b);
    }
  }

  /// Two proxies cannot listen on one host and port.
  void check_endpoints() {
    std::map<std::pair<std::string, std::uint16_t>, const RapSpec*> used;
    for (const RapSpec& r : raps_) {
      if (!r.endpoint) {
        continue;
      }
      auto [it, fresh] = used.emplace(std::make_pair(r.endpoint->host, r.endpoint->port), &r);
      if (!fresh) {
        errors_.push_back(
            {r.endpoint->where, fmt::format("RAP '{}' listens on {}:{}, where RAP '{}' listens too "
                                            "(at {}); give each proxy its own port",
                                            r.id, r.endpoint->host, r.endpoint->port,
                                            it->second->id, it->second->endpoint->where.str())});
      }
    }
  }

  void endpoint(const Element& c, RapSpec& r) {
    if (r.endpoint) {
      errors_.push_back({c.where, fmt::format("RAP '{}' has a second <Endpoint> (the first is at "
                                              "{}); its proxy listens on one",
                                              r.id, r.endpoint->where.str())});
      return;
    }
    AttributeReader a(c, errors_);
    EndpointSpec spec;
    spec.where = c.where;
    spec.host = a.string("Host").value_or(spec.host);
    const auto port = a.integer("Port", {.min = 1, .max = 65535}, Need::Required);
    a.reject_unread();
    if (!port) {
      return;
    }
    spec.port = static_cast<std::uint16_t>(*port);
    r.endpoint = std::move(spec);
  }

  void credentials(const Element& c, RapSpec& r) {
    if (!r.credentials_file.empty()) {
      errors_.push_back({c.where, fmt::format("RAP '{}' has a second <Credentials>", r.id)});
      return;
    }
    AttributeReader a(c, errors_);
    const auto file = a.string("File", Need::Required);
    a.reject_unread();
    if (file) {
      r.credentials_file = beside_roster(c.where, *file);
    }
  }

  void web(const Element& c, RapSpec& r) {
    if (!r.web_token_file.empty()) {
      errors_.push_back({c.where, fmt::format("RAP '{}' has a second <Web> (the first is at {})",
                                              r.id, r.web_where.str())});
      return;
    }
    AttributeReader a(c, errors_);
    const auto file = a.string("TokenFile", Need::Required);
    a.reject_unread();
    if (file) {
      r.web_token_file = beside_roster(c.where, *file);
      r.web_where = c.where;
    }
  }

  void remote_rap(const Element& c, RapSpec& r) {
    if (r.remote) {
      errors_.push_back({c.where, fmt::format("RAP '{}' has a second <RemoteRap> (the first is at "
                                              "{}); a RAP connects to its proxy once",
                                              r.id, r.remote->where.str())});
      return;
    }
    AttributeReader a(c, errors_);
    RemoteRapSpec spec;
    spec.where = c.where;
    spec.host = a.string("Host").value_or(spec.host);
    const auto port = a.integer("Port", {.min = 0, .max = 65535}, Need::Required);
    const auto key = a.string("KeyFile", Need::Required);
    spec.grace = a.seconds("Grace").value_or(spec.grace);
    spec.websocket_host = a.string("WebSocketHost").value_or(spec.websocket_host);
    const auto ws_port = a.integer("WebSocketPort", {.min = 0, .max = 65535});
    spec.hello_deadline =
        a.seconds("HelloDeadline", {.min = 0, .min_exclusive = true}).value_or(spec.hello_deadline);
    if (const auto n = a.integer("MaxAwaitingHello", {.min = 1, .max = 10000})) {
      spec.max_awaiting_hello = static_cast<std::size_t>(*n);
    }
    spec.silent_after = a.seconds("SilentAfter").value_or(spec.silent_after);
    a.reject_unread();
    if (!port || !key) {
      return;
    }
    if (ws_port) {
      spec.websocket_port = static_cast<std::uint16_t>(*ws_port);
    }
    if (!r.adapter.empty()) {
      errors_.push_back(
          {c.where, fmt::format("RAP '{}' names Adapter=\"{}\" and has a <RemoteRap>: "
                                "a remote RAP is served by the RAP protocol, not by "
                                "an adapter in the proxy; remove one",
                                r.id, r.adapter)});
      return;
    }
    spec.port = static_cast<std::uint16_t>(*port);
    spec.key_file = beside_roster(c.where, *key);
    r.remote = std::move(spec);
  }

  void team(const Element& e) {
    AttributeReader a(e, errors_);
    TeamSpec t;
    t.name = maybe(a.string("Name", Need::Required));
    t.where = e.where;
    if (const auto text = a.string("MaxAsked")) {
      const auto parsed = MaxAsked::parse(*text);
      if (!parsed) {
        errors_.push_back({e.attribute("MaxAsked")->value_where,
                           fmt::format("attribute 'MaxAsked' of <Team> must be a count of RAPs "
                                       "(\"3\"), a percentage of the capable RAPs from 0% to "
                                       "100% (\"50%\") or \"infinite\"; found '{}'",
                                       *text)});
      } else {
        t.max_asked = *parsed;
      }
    }
    if (const auto level = a.integer("MaxMetaLevel", {.min = 0, .max = 100})) {
      t.max_meta_level = static_cast<std::size_t>(*level);
    }
    t.recirculation_delay = a.seconds("RecirculationDelay").value_or(t.recirculation_delay);
    a.reject_unread();
    for (const Element& c : e.children) {
      if (c.name != "Communication") {
        continue;
      }
      AttributeReader ca(c, errors_);
      auto& comm = t.communication;
      comm.cost_of_message = ca.real("CostOfMessage", {.min = 0}).value_or(comm.cost_of_message);
      comm.cost_of_miscoordination =
          ca.real("CostOfMiscoordination", {.min = 0}).value_or(comm.cost_of_miscoordination);
      comm.p_unknown = ca.real("PUnknown", {.min = 0, .max = 1}).value_or(comm.p_unknown);
      ca.reject_unread();
    }
    // The name counts as defined even if the team has mistakes, so that its members are not
    // reported as well (the roster is rejected either way).
    if (auto [it, fresh] = team_where_.emplace(t.name, t.where); !fresh) {
      errors_.push_back({t.where, fmt::format("duplicate team '{}'; first defined at {}", t.name,
                                              it->second.str())});
      return;
    }
    team_names_.push_back(t.name);
    if (a.ok()) {
      teams_.push_back(std::move(t));
    }
  }

  void rap(const Element& e) {
    AttributeReader a(e, errors_);
    RapSpec r;
    r.id = maybe(a.string("Id", Need::Required));
    r.where = e.where;
    r.kind =
        a.one_of<RapKind>(
             "Kind",
             {{"robot", RapKind::Robot}, {"agent", RapKind::Agent}, {"person", RapKind::Person}},
             Need::Required)
            .value_or(RapKind::Agent);
    r.adapter = maybe(a.string("Adapter"));
    r.capacity =
        static_cast<std::size_t>(a.integer("Capacity", {.min = 0, .max = 1'000'000}).value_or(1));
    r.allocation_expert = a.boolean("AllocationExpert").value_or(false);
    a.reject_unread();
    const std::size_t before = errors_.size();
    std::map<std::string, SourceLocation> capabilities;
    std::map<std::string, SourceLocation> parameters;
    const Element* autonomy = nullptr;
    for (const Element& c : e.children) {
      if (c.name == "Member") {
        member(c, r);
      } else if (c.name == "Capability") {
        AttributeReader ca(c, errors_);
        const auto name = ca.string("Name", Need::Required);
        const auto value = ca.real("Value", {.min = 0, .max = 1}, Need::Required);
        ca.reject_unread();
        if (!name || !value) {
          continue;
        }
        if (auto [it, fresh] = capabilities.emplace(*name, c.where); !fresh) {
          errors_.push_back({c.where, fmt::format("RAP '{}' lists capability '{}' twice (first "
                                                  "at {})",
                                                  r.id, *name, it->second.str())});
          continue;
        }
        r.capabilities.emplace(*name, *value);
        r.capability_where.emplace(*name, c.where);
      } else if (c.name == "Autonomy") {
        if (autonomy != nullptr) {
          errors_.push_back({c.where, fmt::format("RAP '{}' has a second <Autonomy> (the first "
                                                  "is at {})",
                                                  r.id, autonomy->where.str())});
          continue;
        }
        autonomy = &c;
        r.autonomy = read_autonomy(c);
      } else if (c.name == "Endpoint") {
        endpoint(c, r);
      } else if (c.name == "Credentials") {
        credentials(c, r);
      } else if (c.name == "Web") {
        web(c, r);
      } else if (c.name == "RemoteRap") {
        remote_rap(c, r);
      } else if (c.name == "Parameter") {
        AttributeReader pa(c, errors_);
        const auto name = pa.string("Name", Need::Required);
        const auto value = pa.string("Value");
        pa.reject_unread();
        if (name && !value) {
          errors_.push_back({c.where, "<Parameter> is missing the required attribute 'Value'"});
          continue;
        }
        if (!name) {
          continue;
        }
        if (auto [it, fresh] = parameters.emplace(*name, c.where); !fresh) {
          errors_.push_back({c.where, fmt::format("RAP '{}' sets parameter '{}' twice (first at "
                                                  "{})",
                                                  r.id, *name, it->second.str())});
          continue;
        }
        r.parameters.emplace(*name, *value);
        r.parameter_where.emplace(*name, c.where);
      }
    }
    if (r.teams.empty() && errors_.size() == before) {
      errors_.push_back({e.where, fmt::format("RAP '{}' belongs to no team; add <Member "
                                              "Team=\"...\"/>",
                                              r.id)});
    }
    if (!a.ok() || errors_.size() != before) {
      return;
    }
    if (auto [it, fresh] = rap_where_.emplace(r.id, r.where); !fresh) {
      errors_.push_back({r.where, fmt::format("duplicate RAP id '{}'; first defined at {}", r.id,
                                              it->second.str())});
      return;
    }
    raps_.push_back(std::move(r));
  }

  void member(const Element& c, RapSpec& r) {
    AttributeReader ma(c, errors_);
    const auto team = ma.string("Team", Need::Required);
    ma.reject_unread();
    if (!team) {
      return;
    }
    const SourceLocation at = c.attribute("Team")->value_where;
    if (team_where_.count(*team) == 0) {
      const auto best = did_you_mean(*team, team_names_);
      errors_.push_back(
          {at, fmt::format("RAP '{}' is a member of unknown team '{}'{}", r.id, *team,
                           best                  ? fmt::format("; did you mean '{}'?", *best)
                           : team_names_.empty() ? std::string("; the roster defines no team")
                                                 : fmt::format("; the roster defines {}",
                                                               fmt::join(team_names_, ", ")))});
      return;
    }
    if (std::find(r.teams.begin(), r.teams.end(), *team) != r.teams.end()) {
      errors_.push_back({at, fmt::format("RAP '{}' is a member of team '{}' twice", r.id, *team)});
      return;
    }
    r.teams.push_back(*team);
  }

  AutonomyPolicy read_autonomy(const Element& c) {
    AttributeReader aa(c, errors_);
    AutonomyPolicy p;
    p.where = c.where;
    const std::initializer_list<xml::Choice<AutonomyPolicy::Mode>> modes = {
        {"autonomous", AutonomyPolicy::Mode::Autonomous},
        {"ask", AutonomyPolicy::Mode::Ask},
        {"ask-then-decide", AutonomyPolicy::Mode::AskThenDecide}};
    p.mode = aa.one_of<AutonomyPolicy::Mode>("Policy", modes, Need::Required).value_or(p.mode);
    p.perform = aa.one_of<AutonomyPolicy::Mode>("Perform", modes).value_or(p.perform);
    p.timeout = aa.seconds("Timeout").value_or(p.timeout);
    p.min_capability = aa.real("MinCapability", {.min = 0, .max = 1}).value_or(p.min_capability);
    p.swap_margin = aa.real("SwapMargin", {.min = 0}).value_or(p.swap_margin);
    aa.reject_unread();
    if (aa.ok() && p.mode == AutonomyPolicy::Mode::AskThenDecide && p.timeout.count() == 0) {
      errors_.push_back({c.attribute("Timeout")->value_where,
                         "ask-then-decide needs a Timeout greater than 0 (the time the RAP has "
                         "to answer before its proxy decides)"});
    }
    return p;
  }

  std::vector<Diagnostic>& errors_;
  std::vector<TeamSpec> teams_;
  std::vector<RapSpec> raps_;
  std::vector<std::string> team_names_;
  std::map<std::string, SourceLocation, std::less<>> team_where_;
  std::map<std::string, SourceLocation, std::less<>> rap_where_;
  std::optional<BrokerSpec> broker_;
  std::optional<SourceLocation> broker_where_;
};

Loaded<Roster> read_roster(Loaded<xml::Document> document) {
  Loaded<Roster> result;
  result.errors = std::move(document.errors);
  if (!document.value) {
    return result;
  }
  auto roster = RosterReader(result.errors).read(*document.value);
  sort_diagnostics(result.errors);
  if (result.errors.empty()) {
    result.value = std::move(roster);
  }
  return result;
}

}  // namespace

Loaded<Roster> load_roster(const std::filesystem::path& file) {
  return read_roster(xml::parse_file(file, {.schema = &roster_schema()}));
}

Loaded<Roster> load_roster_from_text(std::string_view xml, std::string_view name) {
  return read_roster(xml::parse_text(xml, name, {.schema = &roster_schema()}));
}

}  // namespace rapteam::top

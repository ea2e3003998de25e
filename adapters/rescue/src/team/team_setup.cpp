#include <stdexcept>

#include <fmt/format.h>

#include <rapteam/core/xml_escape.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/team_setup.hpp>

#include "decimal_text.hpp"

namespace rapteam::rescue_team {

namespace embedded {
std::string_view fight_fire_xml();          // plans/rescue/fight-fire.xml
std::string_view search_building_xml();     // plans/rescue/search-building.xml
std::string_view rescue_civilian_xml();     // plans/rescue/rescue-civilian.xml
std::string_view determine_priority_xml();  // plans/rescue/determine-priority.xml
std::string_view watch_fire_xml();          // plans/rescue/watch-fire.xml
}  // namespace embedded

const std::vector<PlanText>& rescue_plans() {
  static const std::vector<PlanText> plans = {
      {"fight-fire.xml", embedded::fight_fire_xml()},
      {"search-building.xml", embedded::search_building_xml()},
      {"rescue-civilian.xml", embedded::rescue_civilian_xml()},
  };
  return plans;
}

namespace {
// The plans of a team with (or without) a crowd and a camera: the three of seed 003 first, so
// that a team with neither runs exactly those.
std::vector<PlanText> plans_with(bool crowd, bool camera) {
  std::vector<PlanText> all = rescue_plans();
  if (crowd) {
    all.push_back({"determine-priority.xml", embedded::determine_priority_xml()});
  }
  if (camera) {
    all.push_back({"watch-fire.xml", embedded::watch_fire_xml()});
  }
  return all;
}
}  // namespace

const std::vector<PlanText>& rescue_plans(const TeamParameters& params) {
  static const std::vector<PlanText> crowd = plans_with(true, false);
  static const std::vector<PlanText> camera = plans_with(false, true);
  static const std::vector<PlanText> both = plans_with(true, true);
  if (params.crowd.enabled) {
    return params.camera.enabled ? both : crowd;
  }
  return params.camera.enabled ? camera : rescue_plans();
}

std::shared_ptr<const top::PlanLibrary> load_rescue_plans(const TeamParameters& params) {
  std::vector<top::PlanTemplate> templates;
  for (const auto& plan : rescue_plans(params)) {
    auto loaded = top::load_plans_from_text(plan.xml, plan.file);
    for (const auto& t : loaded.get().templates()) {
      templates.push_back(t);
    }
  }
  return std::make_shared<const top::PlanLibrary>(std::move(templates));
}

namespace {

// A number as the roster loader reads it back (xs:decimal: no exponent).
std::string decimal(double v) {
  return detail::decimal_text(v);
}

top::RapSpec member(std::string id, top::RapKind kind, std::string adapter, std::size_t capacity,
                    std::vector<std::string_view> capabilities, const SourceLocation& where) {
  top::RapSpec r;
  r.id = std::move(id);
  r.kind = kind;
  r.adapter = std::move(adapter);
  r.capacity = capacity;
  r.teams = {std::string(kTeamName)};
  for (auto c : capabilities) {
    r.capabilities.emplace(std::string(c), 1.0);
  }
  r.autonomy.mode = top::AutonomyPolicy::Mode::Autonomous;
  r.where = where;
  return r;
}

// Adapter parameters of a RAP made from a scenario element: a mistake in any is reported there.
void set(top::RapSpec& r, std::string name, std::string value) {
  r.parameter_where.emplace(name, r.where);
  r.parameters.emplace(std::move(name), std::move(value));
}

std::string_view mode_name(top::AutonomyPolicy::Mode m) {
  switch (m) {
    case top::AutonomyPolicy::Mode::Ask:
      return "ask";
    case top::AutonomyPolicy::Mode::AskThenDecide:
      return "ask-then-decide";
    case top::AutonomyPolicy::Mode::Autonomous:
      break;
  }
  return "autonomous";
}

}  // namespace

top::Roster make_roster(const rescue::TeamComposition& team, const TeamParameters& params,
                        CityExtent city) {
  top::TeamSpec t;
  t.name = std::string(kTeamName);
  t.max_asked = params.max_asked.value_or(top::MaxAsked::percent(100));
  t.max_meta_level = 2;
  t.recirculation_delay = rapteam::seconds(params.recirculation_delay_s);
  t.communication = {.cost_of_message = 1.0,
                     .cost_of_miscoordination = params.cost_of_miscoordination,
                     .p_unknown = 1.0};
  std::vector<top::RapSpec> raps;
  raps.reserve(static_cast<std::size_t>(team.brigades) + static_cast<std::size_t>(team.robots) +
               static_cast<std::size_t>(team.paramedics) + 4);
  const SourceLocation none;
  for (int i = 1; i <= team.brigades; ++i) {
    raps.push_back(member(fmt::format("brigade-{}", i), top::RapKind::Agent, "rescue.brigade", 1,
                          {"FightFire"}, none));
  }
  for (int i = 1; i <= team.robots; ++i) {
    raps.push_back(member(fmt::format("robot-{}", i), top::RapKind::Robot, "rescue.robot", 1,
                          {"SearchBuilding", "AssistRescue"}, none));
  }
  for (int i = 1; i <= team.paramedics; ++i) {
    raps.push_back(member(fmt::format("paramedic-{}", i), top::RapKind::Person, "rescue.paramedic",
                          1, {"TreatCivilian"}, none));
  }
  if (params.crowd.enabled) {
    // The public, voting on the city map (docs/sdv.md, "Determine priority"): one RAP of many
    // people, whose proxy takes the Determine Priority roles headquarters starts. Capacity 4:
    // rounds queue in the adapter rather than wait in allocation when one overruns a step.
    auto& r = raps.emplace_back(member(std::string(kCrowdId), top::RapKind::Person, "sdv.crowd", 4,
                                       {capability::determine_priority}, params.crowd.where));
    set(r, "crowd", "city");
    set(r, "period", fmt::format("{}", params.crowd.period_s));
    set(r, "belief", "PriorityDecision");
    set(r, "choice-field", "fire");
  }
  if (params.camera.enabled) {
    if (!(city.width_m > 0 && city.height_m > 0)) {
      throw std::invalid_argument("a camera over the city needs the city's extent");
    }
    // The camera over the city (docs/rescue.md): its panorama is the city, in metres. The
    // director watches every Watch Fire role (capacity: one per building it may watch at once);
    // the camera takes no roles (a plan may still point it: PointCamera).
    const auto& c = params.camera;
    auto& d =
        raps.emplace_back(member(std::string(kDirectorId), top::RapKind::Agent, "camera.director",
                                 100000, {capability::watch_fire}, c.where));
    d.autonomy = {};
    set(d, "camera", std::string(kCameraId));
    set(d, "period", fmt::format("{}", c.period_s));
    set(d, "eps", fmt::format("{}", c.eps));
    set(d, "threads", "1");
    set(d, "request-width", fmt::format("{}", c.request_width_m));
    set(d, "request-height", fmt::format("{}", c.request_height_m));
    auto& cam = raps.emplace_back(
        member(std::string(kCameraId), top::RapKind::Robot, "camera.ptz", 1, {}, c.where));
    cam.autonomy = {};
    set(cam, "w", fmt::format("{}", city.width_m));
    set(cam, "h", fmt::format("{}", city.height_m));
    set(cam, "zmin", fmt::format("{}", c.zmin));
    set(cam, "zmax", fmt::format("{}", c.zmax));
    set(cam, "servo", fmt::format("{}", c.servo_s));
  }
  if (params.chief.mode != ChiefMode::None) {
    // His proxy takes every role-allocation role escalated to him (Policy="autonomous": a
    // coordination role takes no domain slot); who performs it is Perform: he does (ask), or
    // his proxy does (autonomous).
    auto& r = raps.emplace_back(
        member(std::string(kChiefId), top::RapKind::Person, "rescue.chief", 1, {}, none));
    r.allocation_expert = true;
    r.autonomy.perform = params.chief.mode == ChiefMode::Autonomous
                             ? top::AutonomyPolicy::Mode::Autonomous
                             : top::AutonomyPolicy::Mode::Ask;
    if (params.chief.mode == ChiefMode::Web) {
      // A person at a page may walk away: his proxy takes a task back when he is late.
      r.autonomy.perform = top::AutonomyPolicy::Mode::AskThenDecide;
      r.autonomy.timeout = rapteam::seconds(params.chief.timeout_s);
      r.web_token_file = params.chief.token_file;
      r.web_where = params.chief.token_where;
    }
    r.parameters.emplace("chief", params.chief.str());
  }
  return top::Roster({std::move(t)}, std::move(raps));
}

std::string roster_to_xml(const top::Roster& roster) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Roster>\n";
  for (const auto& t : roster.teams()) {
    out += fmt::format(
        "  <Team Name=\"{}\" MaxAsked=\"{}\" MaxMetaLevel=\"{}\" RecirculationDelay=\"{}\">\n"
        "    <Communication CostOfMessage=\"{}\" CostOfMiscoordination=\"{}\" PUnknown=\"{}\"/>\n"
        "  </Team>\n",
        xml_escape(t.name), xml_escape(t.max_asked.str()), t.max_meta_level,
        decimal(to_seconds(t.recirculation_delay)), decimal(t.communication.cost_of_message),
        decimal(t.communication.cost_of_miscoordination), decimal(t.communication.p_unknown));
  }
  for (const auto& r : roster.raps()) {
    out += fmt::format("  <Rap Id=\"{}\" Kind=\"{}\"", xml_escape(r.id), top::to_string(r.kind));
    if (!r.adapter.empty()) {
      out += fmt::format(" Adapter=\"{}\"", xml_escape(r.adapter));
    }
    out += fmt::format(" Capacity=\"{}\"", r.capacity);
    if (r.allocation_expert) {
      out += " AllocationExpert=\"true\"";
    }
    out += ">\n";
    for (const auto& team : r.teams) {
      out += fmt::format("    <Member Team=\"{}\"/>\n", xml_escape(team));
    }
    for (const auto& [name, value] : r.capabilities) {
      out += fmt::format("    <Capability Name=\"{}\" Value=\"{}\"/>\n", xml_escape(name),
                         decimal(value));
    }
    out += fmt::format("    <Autonomy Policy=\"{}\"", mode_name(r.autonomy.mode));
    if (r.autonomy.perform != top::AutonomyPolicy::Mode::Autonomous) {
      out += fmt::format(" Perform=\"{}\"", mode_name(r.autonomy.perform));
    }
    if (r.autonomy.perform == top::AutonomyPolicy::Mode::AskThenDecide) {
      out += fmt::format(" Timeout=\"{}\"", decimal(to_seconds(r.autonomy.timeout)));
    }
    out += "/>\n";
    if (!r.web_token_file.empty()) {
      out += fmt::format("    <Web TokenFile=\"{}\"/>\n", xml_escape(r.web_token_file));
    }
    for (const auto& [name, value] : r.parameters) {
      out += fmt::format("    <Parameter Name=\"{}\" Value=\"{}\"/>\n", xml_escape(name),
                         xml_escape(value));
    }
    // Where its proxy is reached across processes (none in a generated roster; `rapteam run
    // --processes` adds them).
    if (r.endpoint) {
      out += fmt::format("    <Endpoint Host=\"{}\" Port=\"{}\"/>\n", xml_escape(r.endpoint->host),
                         r.endpoint->port);
    }
    if (!r.credentials_file.empty()) {
      out += fmt::format("    <Credentials File=\"{}\"/>\n", xml_escape(r.credentials_file));
    }
    if (r.remote) {
      out += fmt::format("    <RemoteRap Host=\"{}\" Port=\"{}\" KeyFile=\"{}\" Grace=\"{}\"/>\n",
                         xml_escape(r.remote->host), r.remote->port, xml_escape(r.remote->key_file),
                         decimal(to_seconds(r.remote->grace)));
    }
    out += "  </Rap>\n";
  }
  if (const auto& b = roster.broker()) {
    out += fmt::format("  <Broker Host=\"{}\" Port=\"{}\" Prefix=\"{}\"", xml_escape(b->host),
                       b->port, xml_escape(b->prefix));
    if (!b->ca_file.empty()) {
      out += fmt::format(" CaFile=\"{}\"", xml_escape(b->ca_file));
    }
    out += "/>\n";
  }
  out += "</Roster>\n";
  return out;
}

std::string make_roster_xml(const rescue::TeamComposition& team, const TeamParameters& params,
                            CityExtent city) {
  return roster_to_xml(make_roster(team, params, city));
}

}  // namespace rapteam::rescue_team

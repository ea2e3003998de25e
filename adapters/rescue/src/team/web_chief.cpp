// The fire chief's console: the run's thread owns every piece of state here; the web server's
// thread only queues what the pages send (inbox_) and sends what publish() built.
#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/rescue/svg.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/web_chief.hpp>
#include <rapteam/web/assets.hpp>

namespace rapteam::web::assets {
std::vector<Asset> chief_pages();  // adapters/rescue/web (cmake/EmbedWebAssets.cmake)
}  // namespace rapteam::web::assets

namespace rapteam::rescue_team {

namespace {

constexpr std::size_t kNotices = 20;
constexpr std::size_t kDecisions = 20;

nlohmann::json roles_json(const std::vector<RoleRef>& roles) {
  auto out = nlohmann::json::array();
  for (const auto& r : roles) {
    out.push_back(r.str());
  }
  return out;
}

}  // namespace

WebChief::WebChief(std::string id, RoleJournal& journal,
                   std::shared_ptr<const RescueCapabilityModel> model, WebChiefOptions options)
    : id_(std::move(id)), journal_(journal), model_(std::move(model)), options_(options) {
  auto assets = web::assets::common();
  for (const auto& a : web::assets::chief_pages()) {
    assets.push_back(a);
  }
  options_.server.index = "chief.html";
  web::Handlers handlers;
  auto queue = [this](web::ClientId client, std::string text) {
    {
      std::lock_guard lock(mutex_);
      inbox_.emplace_back(client, std::move(text));
    }
    arrived_.notify_all();
  };
  handlers.opened = [queue](web::ClientId client) { queue(client, R"({"type":"hello"})"); };
  handlers.message = [queue](web::ClientId client, std::string_view text) {
    queue(client, std::string(text));
  };
  server_ = std::make_unique<web::Server>(options_.server, std::move(assets), std::move(handlers));
  server_->start();
  if (options_.announce != nullptr) {
    auto address = [this](std::string_view page) {
      const std::string url = server_->url(page);
      return options_.show_token ? url
                                 : url.substr(0, url.find("?token=")) +
                                       "?token=(the token in your roster's token file)";
    };
    *options_.announce << "fire chief's console: " << address("chief.html") << "\n"
                       << "team view: " << address("team.html") << "\n"
                       << std::flush;
  }
}

WebChief::~WebChief() {
  server_->stop();
}

void WebChief::set_world(const rescue::Simulation* sim, proxy::SimulatedTeam* team,
                         const web::MessageLog* messages) {
  sim_ = sim;
  team_ = team;
  messages_ = messages;
}

void WebChief::offer(OfferId offer, const RoleInfo& role) {
  context_->answer(offer, role.kind == RoleKind::Allocation);
}

void WebChief::assigned(const RoleInfo& role) {
  if (role.kind != RoleKind::Allocation) {
    return;
  }
  journal_.add(role.role, id_, "chief-task", role.level);
  pending_.push_back(Task{role, to_seconds(context_->now()), false});
  if (watcher_ != nullptr && role.name == capability::fight_fire) {
    if (const auto building = bound_building(role.binding)) {
      watcher_->watch(role.role, *building);
    }
  }
}

void WebChief::revoked(const RoleInfo& role, RevokeReason reason) {
  if (role.kind != RoleKind::Allocation) {
    return;
  }
  if (watcher_ != nullptr) {
    watcher_->unwatch(role.role);
  }
  const auto it = std::find_if(pending_.begin(), pending_.end(),
                               [&](const Task& t) { return t.info.role == role.role; });
  if (it == pending_.end()) {
    return;
  }
  const bool unanswered = !it->answered;
  pending_.erase(it);
  switch (reason) {
    case RevokeReason::Withdrawn:
      notice(fmt::format("{} was withdrawn", role.role.str()));
      break;
    case RevokeReason::Filled:
      if (unanswered) {
        notice(fmt::format("{} no longer needs you: the role was filled", role.role.str()));
      }
      break;
    case RevokeReason::PlanEnded:
      notice(fmt::format("{} is over: its plan ended", role.role.str()));
      break;
    case RevokeReason::Reassigned:
    case RevokeReason::PartnerLost:
      notice(fmt::format("{} was taken from you", role.role.str()));
      break;
  }
}

// His proxy takes a task back without telling him (Semantics::take_back_allocation: the
// PerformTimeout, scheduled when the task reached him, fires at given_at + timeout). The proxy
// still lists the task as his, so the console learns of it from the clock it shares with the
// proxy: once the team's time reaches the deadline, the task is his proxy's.
void WebChief::take_back_late_tasks() {
  if (context_ == nullptr) {
    return;
  }
  const double now = to_seconds(context_->now());
  std::vector<Task> late;
  std::erase_if(pending_, [&](const Task& t) {
    if (now >= t.given_at_s + options_.timeout_s) {
      late.push_back(t);
      return true;
    }
    return false;
  });
  for (const auto& t : late) {
    ++taken_back_;
    journal_.add(t.info.role, id_, "chief-timeout", t.info.level);
    if (watcher_ != nullptr) {
      watcher_->unwatch(t.info.role);
    }
    notice(
        fmt::format("{} was taken back by your proxy at its timeout ({:.0f} s without an "
                    "assignment{}): your proxy allocates it now",
                    t.info.role.str(), options_.timeout_s, t.answered ? ", held" : ""));
  }
}

void WebChief::notice(std::string text) {
  notices_.push_back(fmt::format("t = {:.0f} s: {}", context_ ? to_seconds(context_->now()) : 0.0,
                                 std::move(text)));
  while (notices_.size() > kNotices) {
    notices_.pop_front();
  }
}

WebChief::Task* WebChief::find_task(const std::string& id) {
  for (auto& t : pending_) {
    if (t.info.role.str() == id) {
      return &t;
    }
  }
  return nullptr;
}

void WebChief::refuse(web::ClientId client, const std::string& why) {
  server_->send(client, nlohmann::json{{"type", "refused"}, {"message", why}}.dump());
}

// One message from a page (interfaces/web-api.md, "The fire chief's console"). Everything is
// checked before the proxy hears of it: a malformed message, an unknown task or a brigade that
// cannot take the task is refused with a message the page shows.
void WebChief::handle(web::ClientId client, const std::string& text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    refuse(client, "a message must be a JSON object with a \"type\"");
    return;
  }
  const std::string type = j["type"];
  if (type == "hello") {
    publish(over_);
    return;
  }
  if (type == "finish") {
    if (!over_) {
      refuse(client, "the run is not over yet");
      return;
    }
    finish_ = true;
    return;
  }
  if (type != "assign" && type != "hold" && type != "drop") {
    refuse(client,
           fmt::format("unknown message type '{}' (assign, hold, drop, hello, finish)", type));
    return;
  }
  if (!j.contains("task") || !j["task"].is_string()) {
    refuse(client, fmt::format("'{}' needs a \"task\" (the role to allocate)", type));
    return;
  }
  const std::string task_id = j["task"];
  Task* task = find_task(task_id);
  if (task == nullptr || over_) {
    refuse(client, fmt::format("there is no pending task '{}' (it may have been taken back "
                               "or filled meanwhile)",
                               task_id));
    return;
  }
  if (type == "hold") {
    task->answered = true;
    journal_.add(task->info.role, id_, "chief-held", task->info.level);
    notice(fmt::format("you hold {}", task_id));
  } else if (type == "drop") {
    const RoleInfo info = task->info;
    journal_.add(info.role, id_, "chief-dropped", info.level);
    std::erase_if(pending_, [&](const Task& t) { return t.info.role == info.role; });
    if (watcher_ != nullptr) {
      watcher_->unwatch(info.role);
    }
    context_->drop(info.role);
    notice(fmt::format("you dropped {}", task_id));
  } else {
    if (!j.contains("brigade") || !j["brigade"].is_string()) {
      refuse(client, "'assign' needs a \"brigade\"");
      return;
    }
    const std::string brigade = j["brigade"];
    const auto views = context_->teammates(task->info.role);
    const bool capable = std::any_of(views.begin(), views.end(),
                                     [&](const TeammateView& v) { return v.id == brigade; });
    if (!capable) {
      std::string names;
      for (const auto& v : views) {
        names += (names.empty() ? "" : ", ") + v.id;
      }
      refuse(client, fmt::format("'{}' cannot take {} (capable: {})", brigade, task_id,
                                 names.empty() ? "nobody" : names));
      return;
    }
    const RoleInfo info = task->info;
    journal_.add(info.role, id_, "chief-assigned", info.level, brigade);
    std::erase_if(pending_, [&](const Task& t) { return t.info.role == info.role; });
    context_->assign(info.role, brigade);
    decisions_.push_back(Decision{info.role, brigade});
    while (decisions_.size() > kDecisions) {
      decisions_.pop_front();
    }
    notice(fmt::format("you sent {} to {}", brigade, task_id));
  }
  server_->send(client, nlohmann::json{{"type", "ok"}, {"message", type + " " + task_id}}.dump());
  publish(over_);
}

void WebChief::publish(bool over) {
  nlohmann::json j;
  j["type"] = "state";
  j["over"] = over;
  j["time"] = context_ != nullptr ? to_seconds(context_->now()) : 0.0;
  j["timeout"] = options_.timeout_s;
  j["step_seconds"] = options_.step_seconds;
  j["pace"] = options_.pace_s ? nlohmann::json(*options_.pace_s) : nlohmann::json();
  if (sim_ != nullptr) {
    j["step"] = sim_->steps_done();
    j["steps"] = sim_->scenario().steps;
    std::ostringstream map;
    rescue::CityMapOptions map_options;
    map_options.width_px = 640;
    // The camera's frame (the director's latest), in the city's metres, and drawn on the map.
    const auto frame = camera_ != nullptr ? camera_->frame_box() : std::nullopt;
    if (frame) {
      const camera::Frame f = *camera_->frame();
      j["camera"] = {{"x", f.x},
                     {"y", f.y},
                     {"z", f.z},
                     {"xmin", frame->xmin},
                     {"ymin", frame->ymin},
                     {"xmax", frame->xmax},
                     {"ymax", frame->ymax}};
      map_options.camera_frame =
          rescue::CityRect{frame->xmin, frame->ymin, frame->xmax, frame->ymax};
    } else {
      j["camera"] = nullptr;
    }
    rescue::write_city_map_svg(map, *sim_, map_options);
    j["map"] = map.str();
    const auto& s = sim_->score();
    j["score"] = {{"destroyed", s.destroyed_share},
                  {"on_fire", s.buildings_on_fire},
                  {"civilians_alive", s.civilians_alive},
                  {"civilians", s.civilians},
                  {"rescued", s.civilians_rescued}};
    auto units = nlohmann::json::array();
    for (const auto& u : sim_->units()) {
      nlohmann::json unit{{"id", u.name},
                          {"kind", std::string(rescue::to_string(u.kind))},
                          {"activity", std::string(rescue::to_string(u.activity))},
                          {"water", u.water},
                          {"broken", u.broken}};
      if (team_ != nullptr) {
        const auto& held = team_->proxy(u.name).roles_held();
        unit["roles"] = roles_json(std::vector<RoleRef>(held.begin(), held.end()));
      }
      units.push_back(std::move(unit));
    }
    j["units"] = std::move(units);
  }
  auto tasks = nlohmann::json::array();
  for (const auto& t : pending_) {
    nlohmann::json task{{"id", t.info.role.str()},  {"plan", t.info.role.plan},
                        {"role", t.info.name},      {"priority", t.info.priority},
                        {"given_at", t.given_at_s}, {"deadline", t.given_at_s + options_.timeout_s},
                        {"answered", t.answered}};
    const auto building = bound_building(t.info.binding);
    auto options = nlohmann::json::array();
    for (const auto& v : context_->teammates(t.info.role)) {
      const auto x = state_number(v.state, field::x);
      const auto y = state_number(v.state, field::y);
      const auto water = state_number(v.state, field::water);
      nlohmann::json o{{"brigade", v.id},
                       {"capability", v.capability},
                       {"available", v.available},
                       {"roles", roles_json(v.roles)}};
      o["distance"] = x && y && building ? nlohmann::json(model_->distance_to(*x, *y, *building))
                                         : nlohmann::json();
      o["water"] = water ? nlohmann::json(*water) : nlohmann::json();
      options.push_back(std::move(o));
    }
    task["options"] = std::move(options);
    tasks.push_back(std::move(task));
  }
  j["tasks"] = std::move(tasks);
  j["notices"] = notices_;
  auto decisions = nlohmann::json::array();
  for (const auto& d : decisions_) {
    // What his proxy believes now: the brigade holds the role once it accepted.
    std::string holder;
    if (team_ != nullptr) {
      holder = team_->proxy(id_).holder(d.role).value_or("");
    }
    decisions.push_back({{"task", d.role.str()}, {"brigade", d.brigade}, {"holder", holder}});
  }
  j["decisions"] = std::move(decisions);
  server_->broadcast(j.dump());
  if (team_ != nullptr) {
    server_->broadcast(
        web::team_view_json(team_->proxy(id_), to_seconds(team_->executor().now()), messages_));
  }
}

void WebChief::serve_until(std::optional<std::chrono::steady_clock::time_point> until) {
  for (;;) {
    std::deque<std::pair<web::ClientId, std::string>> batch;
    {
      std::unique_lock lock(mutex_);
      auto ready = [&] { return !inbox_.empty(); };
      if (until) {
        if (!arrived_.wait_until(lock, *until, ready)) {
          return;
        }
      } else {
        const bool waiting_for_him = std::any_of(pending_.begin(), pending_.end(),
                                                 [](const Task& t) { return !t.answered; });
        if ((!waiting_for_him && !over_) || (over_ && finish_)) {
          return;
        }
        arrived_.wait(lock, ready);
      }
      batch.swap(inbox_);
    }
    for (const auto& [client, text] : batch) {
      handle(client, text);
    }
    if (over_ && finish_) {
      return;
    }
  }
}

void WebChief::between_steps(int /*step*/) {
  take_back_late_tasks();
  publish(false);
  if (options_.pace_s) {
    serve_until(std::chrono::steady_clock::now() +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(*options_.pace_s)));
  } else {
    serve_until(std::nullopt);
  }
}

void WebChief::finished() {
  over_ = true;
  notice("the run is over");
  publish(true);
  if (options_.wait_at_end) {
    serve_until(std::nullopt);
  }
}

}  // namespace rapteam::rescue_team

// The voting page's server. Everything but the counters and the end-of-voting signal lives on
// the web server's thread: the crowd, its store, the voters, the batches.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include <rapteam/sdv/store.hpp>
#include <rapteam/sdv_cli/vote_json.hpp>
#include <rapteam/sdv_cli/vote_server.hpp>
#include <rapteam/web/assets.hpp>

namespace rapteam::web::assets {
std::vector<Asset> vote_pages();  // adapters/sdv/web (cmake/EmbedWebAssets.cmake)
}  // namespace rapteam::web::assets

namespace rapteam::sdv_cli {

namespace {

using nlohmann::json;

constexpr std::size_t kRanked = 50;
constexpr std::size_t kPlotted = 200;  // voters whose scores the history keeps per period

}  // namespace

struct VoteServer::State {
  VoteOptions options;
  std::unique_ptr<sdv::SdvStore> store;
  std::unique_ptr<sdv::Crowd> crowd;
  web::Server* server = nullptr;
  std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();
  int period = 0;
  bool voting_over = false;
  std::unordered_map<web::ClientId, std::string> voters;
  json batch = json::array();
  bool changed = false;
  std::uint64_t seq = 0;
  std::vector<PeriodResult> results;
  json history = json::array();
  sdv::Consensus consensus;
  std::atomic<std::uint64_t> accepted{0};
  std::atomic<std::uint64_t> refused{0};
  mutable std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  std::vector<PeriodResult> final_results;

  double now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch).count();
  }

  json period_json() const {
    const auto* s = crowd->session();
    return {{"period", period},
            {"periods", options.periods},
            {"open", s != nullptr},
            {"remaining", s != nullptr ? std::max(0.0, s->closes_at() - now()) : 0.0},
            {"duration", options.period_s}};
  }

  std::string welcome(web::ClientId client) const {
    json j = period_json();
    j["type"] = "welcome";
    j["voter"] = voters.at(client);
    j["question"] = options.question;
    j["width"] = options.crowd.session.grid.width;
    j["height"] = options.crowd.session.grid.height;
    j["cols"] = options.crowd.session.grid.cols;
    j["rows"] = options.crowd.session.grid.rows;
    auto votels = json::array();
    if (const auto* s = crowd->session()) {
      for (const auto& v : s->votels()) {
        votels.push_back({{"voter", v.voter}, {"x", v.at.x}, {"y", v.at.y}, {"t", v.t}});
      }
    }
    j["votels"] = std::move(votels);
    j["history"] = history;
    j["ranking"] = ranking();
    return j.dump();
  }

  json ranking() const { return ranking_json(crowd->leadership(), kRanked); }

  void refuse(web::ClientId client, const std::string& why) {
    refused.fetch_add(1);
    server->send(client, json{{"type", "refused"}, {"message", why}}.dump());
  }

  void handle(web::ClientId client, std::string_view text) {
    const auto j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("type") || !j["type"].is_string()) {
      refuse(client, "a message must be a JSON object with a \"type\"");
      return;
    }
    const std::string type = j["type"];
    if (type == "join") {
      if (!j.contains("voter") || !j["voter"].is_string() || !valid_voter_name(j["voter"])) {
        refuse(client, "a voter's name is 1 to 40 letters, digits, '-', '_' or '.'");
        return;
      }
      voters[client] = j["voter"];
      // Not a whole welcome again: with many voters it carries every votel so far.
      server->send(client, json{{"type", "joined"}, {"voter", voters[client]}}.dump());
      return;
    }
    if (type != "vote") {
      refuse(client, "unknown message type '" + type + "' (join, vote)");
      return;
    }
    const auto& grid = options.crowd.session.grid;
    if (!j.contains("x") || !j.contains("y") || !j["x"].is_number() || !j["y"].is_number()) {
      refuse(client, "a vote needs numbers \"x\" and \"y\"");
      return;
    }
    const double x = j["x"];
    const double y = j["y"];
    if (!std::isfinite(x) || !std::isfinite(y) || x < 0 || y < 0 || x > grid.width ||
        y > grid.height) {
      refuse(client, "a vote must lie on the image: x from 0 to " + json(grid.width).dump() +
                         ", y from 0 to " + json(grid.height).dump());
      return;
    }
    const double t = now();
    if (crowd->session() == nullptr || !crowd->session()->accepting(t)) {
      refuse(client, "voting is closed");
      return;
    }
    const std::string& voter = voters.at(client);
    try {
      const auto& v = crowd->cast(voter, sdv::Point{x, y}, t);
      accepted.fetch_add(1);
      json votel{{"voter", voter}, {"x", v.at.x}, {"y", v.at.y}, {"t", v.t}, {"seq", ++seq}};
      if (j.contains("id") && j["id"].is_number_unsigned()) {
        votel["id"] = j["id"];  // the page's own number for it: lets a voter time the round trip
      }
      batch.push_back(std::move(votel));
      changed = true;
    } catch (const sdv::VotingClosed&) {
      refuse(client, "voting is closed");
    } catch (const std::invalid_argument& e) {
      refuse(client, e.what());
    }
  }

  void flush() {
    if (batch.empty()) {
      return;
    }
    server->broadcast(json{{"type", "votels"}, {"votels", std::move(batch)}}.dump());
    batch = json::array();
  }

  json regions_json(const sdv::Consensus& c) const { return consensus_json(c, period); }

  void live_consensus() {
    if (!changed || crowd->session() == nullptr || crowd->session()->voters() == 0) {
      return;
    }
    changed = false;
    consensus = crowd->session()->consensus();
    server->broadcast(regions_json(consensus).dump());
  }

  void open_period() {
    ++period;
    crowd->open(now(), options.period_s);
    json j = period_json();
    j["type"] = "period";
    server->broadcast(j.dump());
  }

  void close_period() {
    flush();
    sdv::ImageOutcome outcome = crowd->close(now());
    json scores = json::object();
    std::size_t n = 0;
    for (const auto& [voter, score] : crowd->leadership().ranking()) {
      if (n++ >= kPlotted) {
        break;
      }
      scores[voter] = score.low_pass;
    }
    history.push_back({{"period", period}, {"scores", std::move(scores)}});
    json closed = regions_json(outcome.consensus);
    closed["type"] = "closed";
    closed["voters"] = outcome.voters.size();
    closed["votels"] = outcome.votels.size();
    closed["ranking"] = ranking();
    closed["history"] = history;
    results.push_back(PeriodResult{period, std::move(outcome)});
    server->broadcast(closed.dump());
    if (period < options.periods) {
      open_period();
    } else {
      voting_over = true;
      std::lock_guard lock(mutex);
      finished = true;
      final_results = results;
      finished_cv.notify_all();
    }
  }

  void tick() {
    if (voting_over) {
      return;
    }
    if (const auto* s = crowd->session(); s != nullptr && now() >= s->closes_at()) {
      close_period();
      return;
    }
    json j = period_json();
    j["type"] = "tick";
    server->broadcast(j.dump());
  }
};

VoteServer::VoteServer(VoteOptions options) : state_(std::make_shared<State>()) {
  auto& s = *state_;
  s.options = std::move(options);
  if (s.options.periods < 1 || !(s.options.period_s > 0)) {
    throw std::invalid_argument("a vote needs at least one period of positive length");
  }
  if (s.options.db) {
    s.store = std::make_unique<sdv::SdvStore>(*s.options.db);
  }
  s.crowd = std::make_unique<sdv::Crowd>(s.options.crowd_name, s.options.crowd, s.store.get());
  auto assets = web::assets::common();
  for (const auto& a : web::assets::vote_pages()) {
    assets.push_back(a);
  }
  assets.push_back(web::Asset{"image", s.options.image_type, s.options.image});
  s.options.server.index = "vote.html";
  web::Handlers handlers;
  State* raw = state_.get();
  handlers.opened = [raw](web::ClientId client) {
    raw->voters[client] = "voter-" + std::to_string(client);
    raw->server->send(client, raw->welcome(client));
  };
  handlers.message = [raw](web::ClientId client, std::string_view text) {
    raw->handle(client, text);
  };
  handlers.closed = [raw](web::ClientId client) { raw->voters.erase(client); };
  server_ = std::make_unique<web::Server>(s.options.server, std::move(assets), std::move(handlers));
  s.server = server_.get();
  s.epoch = std::chrono::steady_clock::now();
  server_->post([raw] { raw->open_period(); });
  server_->start();
  server_->every(s.options.flush, [raw] { raw->flush(); });
  server_->every(s.options.consensus_every, [raw] { raw->live_consensus(); });
  server_->every(s.options.tick, [raw] { raw->tick(); });
}

VoteServer::~VoteServer() {
  server_->stop();
  if (state_->crowd) {
    try {
      state_->crowd->abandon();  // a period still open when the command stops never counts
    } catch (const std::exception&) {
      // the store failed: the next process marks the image abandoned itself
    }
  }
}

const web::Server& VoteServer::server() const {
  return *server_;
}

bool VoteServer::wait_done(std::chrono::milliseconds timeout) {
  std::unique_lock lock(state_->mutex);
  return state_->finished_cv.wait_for(lock, timeout, [&] { return state_->finished; });
}

std::vector<PeriodResult> VoteServer::results() const {
  std::lock_guard lock(state_->mutex);
  return state_->final_results;
}

std::uint64_t VoteServer::accepted() const {
  return state_->accepted.load();
}
std::uint64_t VoteServer::refused() const {
  return state_->refused.load();
}

}  // namespace rapteam::sdv_cli

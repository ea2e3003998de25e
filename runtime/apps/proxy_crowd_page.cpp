#include "proxy_crowd_page.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include <rapteam/sdv_cli/vote_json.hpp>
#include <rapteam/web/assets.hpp>
#include <rapteam/web/roster_token.hpp>

namespace rapteam::web::assets {
std::vector<Asset> vote_pages();  // adapters/sdv/web (cmake/EmbedWebAssets.cmake)
}  // namespace rapteam::web::assets

namespace rapteam::cli {

namespace {

using nlohmann::json;

// As `rapteam vote`: votels go out in batches, the live consensus at most this often.
constexpr auto kFlush = std::chrono::milliseconds(50);
constexpr auto kConsensus = std::chrono::milliseconds(250);
constexpr std::size_t kPlotted = 200;  // voters whose scores the history keeps per period

// The crowd RAP votes on the image its proxy's role is about, which only the program that gave
// the role has: the page shows a plain board of the grid's size, with the grid's quarters.
std::string board_svg(double width, double height) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\"><rect width=\"{0}\" height=\"{1}\" fill=\"#eef2f6\"/><path d=\"M{2} 0V{1}M0 {3}H{0}\" "
      "stroke=\"#b8c4d0\" stroke-dasharray=\"4 4\"/></svg>",
      width, height, width / 2, height / 2);
}

std::string question_of(const RoleInfo& role) {
  return fmt::format("{}: {}", role.name, role.role.plan);
}

}  // namespace

ProxyCrowdPage::ProxyCrowdPage(const CrowdPageOptions& options, const top::RapSpec& rap,
                               sdv_adapter::CrowdRap& crowd, Executor& executor,
                               boost::asio::io_context& io, std::ostream& announce)
    : crowd_(&crowd), executor_(executor) {
  grid_ = crowd.options().analysis.session.grid;
  image_ = board_svg(grid_.width, grid_.height);
  web::ServerOptions server;
  server.address = options.address;
  server.port = options.port;
  server.token = web::read_token_file(rap);
  server.index = "vote.html";
  const bool show_token = server.token.empty();
  auto assets = web::assets::common();
  for (const auto& a : web::assets::vote_pages()) {
    assets.push_back(a);
  }
  assets.push_back(web::Asset{"image", "image/svg+xml", image_});
  web::Handlers handlers;
  handlers.opened = [this](web::ClientId client) {
    voters_[client] = "voter-" + std::to_string(client);
    server_->send(client, welcome(client));
  };
  handlers.message = [this](web::ClientId client, std::string_view text) { handle(client, text); };
  handlers.closed = [this](web::ClientId client) { voters_.erase(client); };
  server_ = std::make_unique<web::Server>(server, std::move(assets), std::move(handlers), io);
  server_->start();
  if (const auto* open = crowd.open_period()) {
    open_ = *open;
  }
  crowd.listen(*this);
  const std::string url = server_->url("vote.html");
  announce << "voting page of " << rap.id << ": "
           << (show_token
                   ? url
                   : url.substr(0, url.find("?token=")) + "?token=(the token in your token file)")
           << "\n"
           << std::flush;
}

ProxyCrowdPage::~ProxyCrowdPage() {
  alive_.reset();
  if (crowd_ != nullptr) {
    crowd_->unlisten(*this);
  }
  server_->stop();
}

json ProxyCrowdPage::period_json() const {
  const double now = to_seconds(executor_.now());
  json j{{"period", open_ ? open_->id : 0},
         {"periods", (open_ ? open_->id : 0) + (crowd_ != nullptr ? crowd_->queued() : 0)},
         {"open", open_.has_value()},
         {"remaining", open_ ? std::max(0.0, to_seconds(open_->closes_at) - now) : 0.0},
         {"duration", open_ ? to_seconds(open_->closes_at - open_->opens_at) : 0.0}};
  if (open_) {
    j["question"] = question_of(open_->role);
  }
  return j;
}

std::string ProxyCrowdPage::welcome(web::ClientId client) const {
  json j = period_json();
  j["type"] = "welcome";
  j["voter"] = voters_.at(client);
  if (!open_) {
    j["question"] = "No question yet: the crowd's proxy has given it no role to decide";
  }
  const auto& grid = open_ ? open_->grid : grid_;
  j["width"] = grid.width;
  j["height"] = grid.height;
  j["cols"] = grid.cols;
  j["rows"] = grid.rows;
  auto votels = json::array();
  if (const auto* live = crowd_ != nullptr ? crowd_->live() : nullptr; live && open_) {
    for (const auto& v : live->votels()) {
      votels.push_back({{"voter", v.voter}, {"x", v.at.x}, {"y", v.at.y}, {"t", v.t}});
    }
  }
  j["votels"] = std::move(votels);
  j["history"] = history_;
  j["ranking"] = crowd_ != nullptr ? sdv_cli::ranking_json(crowd_->leadership()) : json::array();
  return j.dump();
}

void ProxyCrowdPage::refuse(web::ClientId client, const std::string& why) {
  server_->send(client, json{{"type", "refused"}, {"message", why}}.dump());
}

// A page's message (interfaces/web-api.md, "The voting page"): join or vote, checked as
// `rapteam vote` checks them; a vote goes to the crowd RAP, whose receipt says what became of it.
void ProxyCrowdPage::handle(web::ClientId client, std::string_view text) {
  const auto j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("type") || !j["type"].is_string()) {
    refuse(client, "a message must be a JSON object with a \"type\"");
    return;
  }
  const std::string type = j["type"];
  if (type == "join") {
    if (!j.contains("voter") || !j["voter"].is_string() || !sdv_cli::valid_voter_name(j["voter"])) {
      refuse(client, "a voter's name is 1 to 40 letters, digits, '-', '_' or '.'");
      return;
    }
    voters_[client] = j["voter"];
    server_->send(client, json{{"type", "joined"}, {"voter", voters_[client]}}.dump());
    return;
  }
  if (type != "vote") {
    refuse(client, "unknown message type '" + type + "' (join, vote)");
    return;
  }
  if (!j.contains("x") || !j.contains("y") || !j["x"].is_number() || !j["y"].is_number()) {
    refuse(client, "a vote needs numbers \"x\" and \"y\"");
    return;
  }
  if (crowd_ == nullptr || !open_) {
    refuse(client, "voting is closed");
    return;
  }
  const double x = j["x"];
  const double y = j["y"];
  const auto& grid = open_->grid;
  if (!std::isfinite(x) || !std::isfinite(y) || x < 0 || y < 0 || x > grid.width ||
      y > grid.height) {
    refuse(client, "a vote must lie on the image: x from 0 to " + json(grid.width).dump() +
                       ", y from 0 to " + json(grid.height).dump());
    return;
  }
  const std::string& voter = voters_.at(client);
  const auto receipt = crowd_->vote(open_->id, voter, sdv::Point{x, y});
  if (!receipt.counted()) {
    refuse(client, receipt.message.empty() ? "voting is closed" : receipt.message);
    return;
  }
  json votel{{"voter", voter}, {"x", x}, {"y", y}, {"t", receipt.t}, {"seq", ++seq_}};
  if (j.contains("id") && j["id"].is_number_unsigned()) {
    votel["id"] = j["id"];
  }
  batch_.push_back(std::move(votel));
  if (!flush_due_) {
    flush_due_ = true;
    executor_.schedule_after(kFlush, [this, alive = std::weak_ptr<bool>(alive_)] {
      if (!alive.expired()) {
        flush_due_ = false;
        flush();
      }
    });
  }
  if (!consensus_due_) {
    consensus_due_ = true;
    executor_.schedule_after(kConsensus, [this, alive = std::weak_ptr<bool>(alive_)] {
      if (!alive.expired()) {
        consensus_due_ = false;
        live_consensus();
      }
    });
  }
}

void ProxyCrowdPage::flush() {
  if (batch_.empty()) {
    return;
  }
  server_->broadcast(json{{"type", "votels"}, {"votels", std::move(batch_)}}.dump());
  batch_ = json::array();
}

void ProxyCrowdPage::live_consensus() {
  const auto* live = crowd_ != nullptr ? crowd_->live() : nullptr;
  if (live == nullptr || !open_ || live->voters() == 0) {
    return;
  }
  server_->broadcast(
      sdv_cli::consensus_json(live->consensus(), static_cast<int>(open_->id)).dump());
}

void ProxyCrowdPage::period_opened(sdv_adapter::CrowdRap& /*rap*/,
                                   const sdv_adapter::OpenPeriod& period) {
  open_ = period;
  batch_ = json::array();
  json j = period_json();
  j["type"] = "period";
  server_->broadcast(j.dump());
}

void ProxyCrowdPage::period_closed(sdv_adapter::CrowdRap& rap,
                                   const sdv_adapter::Decision& decision) {
  flush();
  open_.reset();
  json scores = json::object();
  std::size_t n = 0;
  for (const auto& [voter, score] : rap.leadership().ranking()) {
    if (n++ >= kPlotted) {
      break;
    }
    scores[voter] = score.low_pass;
  }
  history_.push_back({{"period", decision.period}, {"scores", std::move(scores)}});
  json closed =
      sdv_cli::consensus_json(decision.outcome.consensus, static_cast<int>(decision.period));
  closed["type"] = "closed";
  closed["voters"] = decision.outcome.voters.size();
  closed["votels"] = decision.outcome.votels.size();
  closed["ranking"] = sdv_cli::ranking_json(rap.leadership());
  closed["history"] = history_;
  server_->broadcast(closed.dump());
  json tick = period_json();
  tick["type"] = "tick";
  server_->broadcast(tick.dump());
}

void ProxyCrowdPage::period_abandoned(sdv_adapter::CrowdRap& /*rap*/,
                                      const sdv_adapter::OpenPeriod& /*period*/) {
  open_.reset();
  batch_ = json::array();
  json tick = period_json();
  tick["type"] = "tick";
  server_->broadcast(tick.dump());
}

void ProxyCrowdPage::detached(sdv_adapter::CrowdRap& /*rap*/) {
  crowd_ = nullptr;
  open_.reset();
}

}  // namespace rapteam::cli

#include <cmath>
#include <utility>

#include <rapteam/sdv_cli/vote_json.hpp>
#include <rapteam/sdv_cli/vote_page.hpp>

namespace rapteam::web::assets {
std::vector<Asset> vote_pages();  // adapters/sdv/web (cmake/EmbedWebAssets.cmake)
}  // namespace rapteam::web::assets

namespace rapteam::sdv_cli {

namespace {

using nlohmann::json;

constexpr std::size_t kPlotted = 200;  // voters whose scores the history keeps per period

}  // namespace

std::vector<web::Asset> VotePage::assets(std::string_view image_type, std::string_view image) {
  auto assets = web::assets::common();
  for (const auto& a : web::assets::vote_pages()) {
    assets.push_back(a);
  }
  // Views of the caller's strings (until 2026-12-18 of parameters taken by value, which died
  // when this returned: the server then read freed memory for /image).
  assets.push_back(web::Asset{"image", image_type, image});
  return assets;
}

web::Handlers VotePage::handlers() {
  web::Handlers handlers;
  handlers.opened = [this](web::ClientId client) {
    voters_[client] = "voter-" + std::to_string(client);
    server_->send(client, welcome(client));
  };
  handlers.message = [this](web::ClientId client, std::string_view text) { handle(client, text); };
  handlers.closed = [this](web::ClientId client) { voters_.erase(client); };
  return handlers;
}

std::string VotePage::welcome(web::ClientId client) const {
  json j = owner_.period_json();
  j["type"] = "welcome";
  j["voter"] = voters_.at(client);
  j["question"] = owner_.question();
  const auto& grid = owner_.image_grid();
  j["width"] = grid.width;
  j["height"] = grid.height;
  j["cols"] = grid.cols;
  j["rows"] = grid.rows;
  auto votels = json::array();
  if (const auto* live = owner_.live()) {
    for (const auto& v : live->votels()) {
      votels.push_back({{"voter", v.voter}, {"x", v.at.x}, {"y", v.at.y}, {"t", v.t}});
    }
  }
  j["votels"] = std::move(votels);
  j["history"] = history_;
  const auto* board = owner_.leadership();
  j["ranking"] = board != nullptr ? ranking_json(*board) : json::array();
  return j.dump();
}

void VotePage::refuse(web::ClientId client, const std::string& why) {
  refused_.fetch_add(1);
  server_->send(client, json{{"type", "refused"}, {"message", why}}.dump());
}

void VotePage::handle(web::ClientId client, std::string_view text) {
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
    voters_[client] = j["voter"];
    // Not a whole welcome again: with many voters it carries every votel so far.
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
  const auto* grid = owner_.voting_grid();
  if (grid == nullptr) {
    refuse(client, "voting is closed");
    return;
  }
  const double x = j["x"];
  const double y = j["y"];
  if (!std::isfinite(x) || !std::isfinite(y) || x < 0 || y < 0 || x > grid->width ||
      y > grid->height) {
    refuse(client, "a vote must lie on the image: x from 0 to " + json(grid->width).dump() +
                       ", y from 0 to " + json(grid->height).dump());
    return;
  }
  const std::string& voter = voters_.at(client);
  const auto cast = owner_.cast(voter, sdv::Point{x, y});
  if (const auto* why = std::get_if<std::string>(&cast)) {
    refuse(client, *why);
    return;
  }
  const auto& counted = std::get<Counted>(cast);
  accepted_.fetch_add(1);
  json votel{{"voter", voter},
             {"x", counted.at.x},
             {"y", counted.at.y},
             {"t", counted.t},
             {"seq", ++seq_}};
  if (j.contains("id") && j["id"].is_number_unsigned()) {
    votel["id"] = j["id"];  // the page's own number for it: lets a voter time the round trip
  }
  batch_.push_back(std::move(votel));
}

void VotePage::flush() {
  if (batch_.empty()) {
    return;
  }
  server_->broadcast(json{{"type", "votels"}, {"votels", std::move(batch_)}}.dump());
  batch_ = json::array();
}

void VotePage::announce(std::string_view type) {
  json j = owner_.period_json();
  j["type"] = std::string(type);
  server_->broadcast(j.dump());
}

void VotePage::consensus(const sdv::Consensus& consensus, int period) {
  server_->broadcast(consensus_json(consensus, period).dump());
}

void VotePage::closed(int period, const sdv::ImageOutcome& outcome,
                      const sdv::LeadershipBoard& board) {
  json scores = json::object();
  std::size_t n = 0;
  for (const auto& [voter, score] : board.ranking()) {
    if (n++ >= kPlotted) {
      break;
    }
    scores[voter] = score.low_pass;
  }
  history_.push_back({{"period", period}, {"scores", std::move(scores)}});
  json closed = consensus_json(outcome.consensus, period);
  closed["type"] = "closed";
  closed["voters"] = outcome.voters.size();
  closed["votels"] = outcome.votels.size();
  closed["ranking"] = ranking_json(board);
  closed["history"] = history_;
  server_->broadcast(closed.dump());
}

}  // namespace rapteam::sdv_cli

#include "proxy_crowd_page.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include <rapteam/web/roster_token.hpp>

namespace rapteam::cli {

namespace {

using nlohmann::json;

// As `rapteam vote`: votels go out in batches, the live consensus at most this often.
constexpr auto kFlush = std::chrono::milliseconds(50);
constexpr auto kConsensus = std::chrono::milliseconds(250);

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
  server.index = sdv_cli::VotePage::kIndex;
  const bool show_token = server.token.empty();
  server_ = std::make_unique<web::Server>(
      server, sdv_cli::VotePage::assets("image/svg+xml", image_), page_.handlers(), io);
  page_.attach(*server_);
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

std::string ProxyCrowdPage::question() const {
  return open_ ? question_of(open_->role)
               : "No question yet: the crowd's proxy has given it no role to decide";
}

const sdv::ImageGrid& ProxyCrowdPage::image_grid() const {
  return open_ ? open_->grid : grid_;
}

const sdv::VotingSession* ProxyCrowdPage::live() const {
  return crowd_ != nullptr && open_ ? crowd_->live() : nullptr;
}

const sdv::LeadershipBoard* ProxyCrowdPage::leadership() const {
  return crowd_ != nullptr ? &crowd_->leadership() : nullptr;
}

const sdv::ImageGrid* ProxyCrowdPage::voting_grid() const {
  return crowd_ != nullptr && open_ ? &open_->grid : nullptr;
}

// A vote the page checked (interfaces/web-api.md, "The voting page") goes to the crowd RAP, whose
// receipt says what became of it; the votels go out in batches, the live consensus at most every
// kConsensus.
std::variant<sdv_cli::VotePage::Counted, std::string> ProxyCrowdPage::cast(const std::string& voter,
                                                                           sdv::Point at) {
  const auto receipt = crowd_->vote(open_->id, voter, at);
  if (!receipt.counted()) {
    return receipt.message.empty() ? std::string("voting is closed") : receipt.message;
  }
  if (!flush_due_) {
    flush_due_ = true;
    executor_.schedule_after(kFlush, [this, alive = std::weak_ptr<bool>(alive_)] {
      if (!alive.expired()) {
        flush_due_ = false;
        page_.flush();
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
  return sdv_cli::VotePage::Counted{at, receipt.t};
}

void ProxyCrowdPage::live_consensus() {
  const auto* live = crowd_ != nullptr ? crowd_->live() : nullptr;
  if (live == nullptr || !open_ || live->voters() == 0) {
    return;
  }
  page_.consensus(live->consensus(), static_cast<int>(open_->id));
}

void ProxyCrowdPage::period_opened(sdv_adapter::CrowdRap& /*rap*/,
                                   const sdv_adapter::OpenPeriod& period) {
  open_ = period;
  page_.drop_unsent();
  page_.announce("period");
}

void ProxyCrowdPage::period_closed(sdv_adapter::CrowdRap& rap,
                                   const sdv_adapter::Decision& decision) {
  page_.flush();
  open_.reset();
  page_.closed(static_cast<int>(decision.period), decision.outcome, rap.leadership());
  page_.announce("tick");
}

void ProxyCrowdPage::period_abandoned(sdv_adapter::CrowdRap& /*rap*/,
                                      const sdv_adapter::OpenPeriod& /*period*/) {
  open_.reset();
  page_.drop_unsent();
  page_.announce("tick");
}

void ProxyCrowdPage::detached(sdv_adapter::CrowdRap& /*rap*/) {
  crowd_ = nullptr;
  open_.reset();
}

}  // namespace rapteam::cli

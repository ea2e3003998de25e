// The voting page's server over a crowd of its own (the page's sessions: VotePage). Everything
// but the counters and the end-of-voting signal lives on the web server's thread: the crowd, its
// store, the page.
#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <variant>

#include <nlohmann/json.hpp>

#include <rapteam/sdv/store.hpp>
#include <rapteam/sdv_cli/vote_page.hpp>
#include <rapteam/sdv_cli/vote_server.hpp>

namespace rapteam::sdv_cli {

namespace {

using nlohmann::json;

}  // namespace

struct VoteServer::State final : VotePage::Owner {
  VoteOptions options;
  std::unique_ptr<sdv::SdvStore> store;
  std::unique_ptr<sdv::Crowd> crowd;
  VotePage page{*this};
  std::chrono::steady_clock::time_point epoch = std::chrono::steady_clock::now();
  int period = 0;
  bool voting_over = false;
  bool changed = false;
  std::vector<PeriodResult> results;
  sdv::Consensus consensus;
  mutable std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  std::vector<PeriodResult> final_results;

  double now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch).count();
  }

  json period_json() const override {
    const auto* s = crowd->session();
    return {{"period", period},
            {"periods", options.periods},
            {"open", s != nullptr},
            {"remaining", s != nullptr ? std::max(0.0, s->closes_at() - now()) : 0.0},
            {"duration", options.period_s}};
  }
  std::string question() const override { return options.question; }
  const sdv::ImageGrid& image_grid() const override { return options.crowd.session.grid; }
  const sdv::VotingSession* live() const override { return crowd->session(); }
  const sdv::LeadershipBoard* leadership() const override { return &crowd->leadership(); }
  // The image is the same in every period; whether one is open is cast's to say.
  const sdv::ImageGrid* voting_grid() const override { return &options.crowd.session.grid; }

  std::variant<VotePage::Counted, std::string> cast(const std::string& voter,
                                                    sdv::Point at) override {
    const double t = now();
    if (crowd->session() == nullptr || !crowd->session()->accepting(t)) {
      return std::string("voting is closed");
    }
    try {
      const auto& v = crowd->cast(voter, at, t);
      changed = true;
      return VotePage::Counted{v.at, v.t};
    } catch (const sdv::VotingClosed&) {
      return std::string("voting is closed");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
  }

  void live_consensus() {
    if (!changed || crowd->session() == nullptr || crowd->session()->voters() == 0) {
      return;
    }
    changed = false;
    consensus = crowd->session()->consensus();
    page.consensus(consensus, period);
  }

  void open_period() {
    ++period;
    crowd->open(now(), options.period_s);
    page.announce("period");
  }

  void close_period() {
    page.flush();
    sdv::ImageOutcome outcome = crowd->close(now());
    page.closed(period, outcome, crowd->leadership());
    results.push_back(PeriodResult{period, std::move(outcome)});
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
    page.announce("tick");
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
  s.options.server.index = VotePage::kIndex;
  State* raw = state_.get();
  server_ = std::make_unique<web::Server>(
      s.options.server, VotePage::assets(s.options.image_type, s.options.image), s.page.handlers());
  s.page.attach(*server_);
  s.epoch = std::chrono::steady_clock::now();
  server_->post([raw] { raw->open_period(); });
  server_->start();
  server_->every(s.options.flush, [raw] { raw->page.flush(); });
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
  return state_->page.accepted();
}
std::uint64_t VoteServer::refused() const {
  return state_->page.refused();
}

}  // namespace rapteam::sdv_cli

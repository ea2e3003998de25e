// The voting page's sessions on a web server (interfaces/web-api.md, "The voting page"), as every
// server of it keeps them: the voters connected and their names, the page's messages checked
// (join, vote), votes refused with a reason, counted votels batched for every page, the scores
// over periods and the messages that announce periods. What a period is and where a vote goes is
// the owner's: `rapteam vote` (VoteServer, over its own sdv::Crowd) and a crowd RAP's proxy
// (`rapteam proxy --crowd-web-port`, over the CrowdRap). Not thread-safe: everything but the
// counters runs on the web server's thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include <rapteam/sdv/consensus.hpp>
#include <rapteam/sdv/image_grid.hpp>
#include <rapteam/sdv/leadership.hpp>
#include <rapteam/sdv/voting_image.hpp>
#include <rapteam/sdv/voting_session.hpp>
#include <rapteam/web/assets.hpp>
#include <rapteam/web/server.hpp>

namespace rapteam::sdv_cli {

class VotePage {
 public:
  /// A vote as it was counted: where and when (seconds into its period).
  struct Counted {
    sdv::Point at;
    double t = 0.0;
  };
  /// What the page asks of its owner; called on the web server's thread.
  class Owner {
   public:
    virtual ~Owner() = default;
    /// The period now: {"period","periods","open","remaining","duration"} and whatever else the
    /// owner shows with every "welcome", "period" and "tick".
    [[nodiscard]] virtual nlohmann::json period_json() const = 0;
    /// The question a newly connected page shows.
    [[nodiscard]] virtual std::string question() const = 0;
    /// The voting image's size and grid, as a newly connected page draws it.
    [[nodiscard]] virtual const sdv::ImageGrid& image_grid() const = 0;
    /// The open period's votels so far (a newly connected page draws them); null when none.
    [[nodiscard]] virtual const sdv::VotingSession* live() const = 0;
    /// The voters' scores to rank; null when there are none to show.
    [[nodiscard]] virtual const sdv::LeadershipBoard* leadership() const = 0;
    /// The image a vote must lie on; null when no period takes votes ("voting is closed").
    [[nodiscard]] virtual const sdv::ImageGrid* voting_grid() const = 0;
    /// Casts a vote that lies on voting_grid(): how it was counted, or why not (for the voter).
    /// When counted, the owner sees to it that flush() and its live consensus follow.
    virtual std::variant<Counted, std::string> cast(const std::string& voter, sdv::Point at) = 0;
  };

  /// The page that index.html redirects to.
  static constexpr const char* kIndex = "vote.html";
  /// The files the page needs: the shared ones, the voting page's, and the image as /image.
  /// An Asset holds views: `image_type` and `image` must outlive the server built from these.
  [[nodiscard]] static std::vector<web::Asset> assets(std::string_view image_type,
                                                      std::string_view image);

  explicit VotePage(Owner& owner) : owner_(owner) {}
  VotePage(const VotePage&) = delete;
  VotePage& operator=(const VotePage&) = delete;

  /// The handlers to give the server: a page that connects is voter "voter-N" (N its client
  /// id) until it joins under a name of its own, and is sent a "welcome".
  [[nodiscard]] web::Handlers handlers();
  /// The server the handlers were given to; before it starts.
  void attach(web::Server& server) { server_ = &server; }

  /// Sends the counted votels not sent yet to every page, in one "votels" message.
  void flush();
  /// Forgets the counted votels not sent yet (their period ended without them).
  void drop_unsent() { batch_ = nlohmann::json::array(); }
  /// period_json() as a message of `type` ("period", "tick") to every page.
  void announce(std::string_view type);
  /// `consensus` (of `period`) as a "consensus" message to every page.
  void consensus(const sdv::Consensus& consensus, int period);
  /// A period closed: its scores join the history, and every page is sent a "closed" message
  /// (regions, counts, ranking, history). Call flush() first.
  void closed(int period, const sdv::ImageOutcome& outcome, const sdv::LeadershipBoard& board);

  /// Votes counted and messages refused so far (read on any thread).
  [[nodiscard]] std::uint64_t accepted() const { return accepted_.load(); }
  [[nodiscard]] std::uint64_t refused() const { return refused_.load(); }

 private:
  void handle(web::ClientId client, std::string_view text);
  void refuse(web::ClientId client, const std::string& why);
  [[nodiscard]] std::string welcome(web::ClientId client) const;

  Owner& owner_;
  web::Server* server_ = nullptr;
  std::unordered_map<web::ClientId, std::string> voters_;
  nlohmann::json batch_ = nlohmann::json::array();
  nlohmann::json history_ = nlohmann::json::array();
  std::uint64_t seq_ = 0;
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> refused_{0};
};

}  // namespace rapteam::sdv_cli

// The voting page's server (issue 15; seeds 000 and 001): people vote on one picture in a browser.
// Each voting period shows the image, the question and a countdown; every votel appears on every
// page as it arrives (batched every `flush_ms`), the consensus regions and the majority region
// are redrawn as they form, and when a period closes the voters are ranked by leadership score
// and the scores over periods are plotted. Periods, votels, results and scores are stored as the
// crowd RAP stores them (rapteam::sdv::Crowd over an SdvStore). interfaces/web-api.md, "The
// voting page", is the protocol.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/sdv/crowd.hpp>
#include <rapteam/web/server.hpp>

namespace rapteam::sdv_cli {

struct VoteOptions {
  web::ServerOptions server;
  std::string question;
  /// The picture's bytes and MIME type (served as /image); its votes are in image units of
  /// crowd.session.grid (width x height; y grows down, as on the page).
  std::string image;
  std::string image_type = "image/png";
  double period_s = 30.0;  ///< seed 001 IV: 30- to 60-s voting images
  int periods = 1;
  std::string crowd_name = "web";
  sdv::CrowdOptions crowd;
  /// SQLite file for the crowd's images, votels, results and scores; none: nothing is stored.
  std::optional<std::filesystem::path> db;
  std::chrono::milliseconds flush = std::chrono::milliseconds(50);
  std::chrono::milliseconds consensus_every = std::chrono::milliseconds(250);
  /// How often the countdown is sent (pages count down between ticks themselves) and the period
  /// checked for its end.
  std::chrono::milliseconds tick = std::chrono::milliseconds(500);
};

/// One period's outcome as the server saw it.
struct PeriodResult {
  int period = 0;
  sdv::ImageOutcome outcome;
};

class VoteServer {
 public:
  /// Opens the store (throws sdv::StoreError) and starts serving; the first period opens at
  /// once.
  explicit VoteServer(VoteOptions options);
  ~VoteServer();
  VoteServer(const VoteServer&) = delete;
  VoteServer& operator=(const VoteServer&) = delete;

  [[nodiscard]] const web::Server& server() const;
  /// Blocks until every period closed (or `timeout`); true when they all did.
  bool wait_done(std::chrono::milliseconds timeout);
  /// The closed periods (call after wait_done() returned true).
  [[nodiscard]] std::vector<PeriodResult> results() const;
  /// Votes accepted and refused so far (read on any thread).
  [[nodiscard]] std::uint64_t accepted() const;
  [[nodiscard]] std::uint64_t refused() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
  std::unique_ptr<web::Server> server_;
};

}  // namespace rapteam::sdv_cli

// `rapteam proxy --crowd-web-port PORT`: the voting page (issue 15, "a crowd RAP's proxy serves
// it") of a crowd RAP (Adapter="sdv.crowd") this process runs. Each voting period the crowd RAP
// opens for a coordination role its proxy gave it is shown on the page - the voting image, the
// question (the role and its plan), the countdown, every votel as it arrives, the consensus
// regions and the majority region, the voters ranked by leadership score and their scores over
// periods - and a click is a vote, handed to CrowdRap::vote. The decision is the crowd RAP's, as
// without the page (posted as beliefs, stored in its store). interfaces/web-api.md, "The voting
// page", is the protocol.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <variant>

#include <nlohmann/json.hpp>

#include <rapteam/interfaces/executor.hpp>
#include <rapteam/sdv_adapter/crowd_rap.hpp>
#include <rapteam/sdv_cli/vote_page.hpp>
#include <rapteam/top/roster_model.hpp>
#include <rapteam/web/server.hpp>

namespace rapteam::cli {

struct CrowdPageOptions {
  std::string address = "127.0.0.1";  ///< --web-address
  std::uint16_t port = 0;             ///< --crowd-web-port (0: a free port)
};

/// Serves `crowd`'s voting page on `io` (the io_context that runs the crowd RAP's proxy, whose
/// executor is `executor`: the page's handlers and the crowd RAP's listener run on one thread)
/// until destroyed. The token is the first line of the RAP's roster <Web TokenFile>, else a new
/// one; the address is printed to `announce` (with the token only when it was generated).
/// Construct after the proxy started (its RAP is attached); destroy on the io_context's thread or
/// while it does not run. Throws LoadError for an unreadable token file, std::runtime_error when
/// it cannot listen.
class ProxyCrowdPage final : public sdv_adapter::CrowdListener, private sdv_cli::VotePage::Owner {
 public:
  ProxyCrowdPage(const CrowdPageOptions& options, const top::RapSpec& rap,
                 sdv_adapter::CrowdRap& crowd, Executor& executor, boost::asio::io_context& io,
                 std::ostream& announce);
  ~ProxyCrowdPage() override;
  ProxyCrowdPage(const ProxyCrowdPage&) = delete;
  ProxyCrowdPage& operator=(const ProxyCrowdPage&) = delete;

  void period_opened(sdv_adapter::CrowdRap& rap, const sdv_adapter::OpenPeriod& period) override;
  void period_closed(sdv_adapter::CrowdRap& rap, const sdv_adapter::Decision& decision) override;
  void period_abandoned(sdv_adapter::CrowdRap& rap, const sdv_adapter::OpenPeriod& period) override;
  void detached(sdv_adapter::CrowdRap& rap) override;

  [[nodiscard]] const web::Server& server() const { return *server_; }

 private:
  // VotePage::Owner: the period is the crowd RAP's open one; a vote goes to the crowd RAP.
  nlohmann::json period_json() const override;
  std::string question() const override;
  const sdv::ImageGrid& image_grid() const override;
  const sdv::VotingSession* live() const override;
  const sdv::LeadershipBoard* leadership() const override;
  const sdv::ImageGrid* voting_grid() const override;
  std::variant<sdv_cli::VotePage::Counted, std::string> cast(const std::string& voter,
                                                             sdv::Point at) override;
  void live_consensus();

  sdv_adapter::CrowdRap* crowd_;  // null once it is gone
  Executor& executor_;
  sdv::ImageGrid grid_;  // the crowd's voting image, while no period is open
  std::string image_;    // the voting image: an SVG of the grid's size
  std::optional<sdv_adapter::OpenPeriod> open_;
  sdv_cli::VotePage page_{*this};
  bool flush_due_ = false;
  bool consensus_due_ = false;
  std::unique_ptr<web::Server> server_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace rapteam::cli

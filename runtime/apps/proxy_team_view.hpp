// `rapteam proxy --web-port PORT`: the read-only team view (issue 15, "any proxy can serve it,
// read-only, with its own token") of every proxy this process runs, served by one web::Server on
// the proxies' io_context and fed by their rule-firing events (proxy::EventObserver): after an
// input was handled, its proxy's view is rebuilt and sent to the pages that show that proxy, if
// it changed. interfaces/web-api.md, "The team view", is the protocol.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <rapteam/interfaces/executor.hpp>
#include <rapteam/proxy/proxy.hpp>
#include <rapteam/top/roster_model.hpp>
#include <rapteam/web/server.hpp>
#include <rapteam/web/team_view.hpp>

namespace rapteam::cli {

struct TeamViewOptions {
  std::string address = "127.0.0.1";  ///< --web-address: loopback unless told
  std::optional<std::uint16_t> port;  ///< --web-port: none: no team view; 0: a free port
  std::string token_file;             ///< --web-token-file: overrides the roster's <Web>
};

/// Serves the team view (web::team_view_json) of each proxy named at construction until
/// destroyed: a page shows the proxy its URL names (`team.html?proxy=ID`; the first one without).
/// The token is the first line of options.token_file, else of the first proxy's roster
/// <Web TokenFile>, else a new one; each view's address is printed to `announce` (with the token
/// only when it was generated). Every message a page sends except its hello is refused: the view
/// is read-only. Everything runs on the io_context's thread (construct, serve and destroy there,
/// or while it does not run); throws LoadError for an unreadable token file.
class ProxyTeamView {
 public:
  ProxyTeamView(const TeamViewOptions& options, const top::Roster& roster,
                const std::vector<std::string>& proxies, Executor& executor,
                boost::asio::io_context& io);
  ~ProxyTeamView();
  ProxyTeamView(const ProxyTeamView&) = delete;
  ProxyTeamView& operator=(const ProxyTeamView&) = delete;

  /// What proxy `id`'s ProxyServices::observer must be (the view is fed by it); null for a
  /// proxy not named at construction.
  proxy::EventObserver* observer(const std::string& id);
  /// Starts serving, once every proxy was built: `proxies` are those named at construction.
  /// Throws std::runtime_error when it cannot listen.
  void serve(const std::vector<const proxy::Proxy*>& proxies, std::ostream& announce);

  [[nodiscard]] const web::Server& server() const { return *server_; }

 private:
  struct Feed;
  void hello(web::ClientId client, std::string_view text);
  void dropped(web::ClientId client);

  TeamViewOptions options_;
  Executor& executor_;
  boost::asio::io_context& io_;
  std::string token_;
  std::vector<std::string> order_;                      // the proxies, as named
  std::map<std::string, std::unique_ptr<Feed>> feeds_;  // by proxy id
  std::map<web::ClientId, Feed*> pages_;                // which view each page shows
  std::unique_ptr<web::Server> server_;
  bool show_token_ = false;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace rapteam::cli

// `rapteam proxy --web-port PORT`: the read-only team view (issue 15, "any proxy can serve it,
// read-only, with its own token") of the first proxy this process runs, served by a web::Server
// on its own thread and fed from the proxies' thread.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>

#include <rapteam/interfaces/executor.hpp>
#include <rapteam/proxy/proxy.hpp>
#include <rapteam/top/roster_model.hpp>
#include <rapteam/web/server.hpp>

namespace rapteam::cli {

struct TeamViewOptions {
  std::string address = "127.0.0.1";  ///< --web-address: loopback unless told
  std::optional<std::uint16_t> port;  ///< --web-port: none: no team view; 0: a free port
  std::string token_file;             ///< --web-token-file: overrides the roster's <Web>
};

/// Serves `proxy`'s team view (web::team_view_json) until destroyed. The token is the first line
/// of options.token_file, else of the RAP's roster <Web TokenFile>, else a new one; the address is
/// printed to `announce` with the token only when it was generated. Every message a page sends
/// except its hello is refused: the view is read-only. Construct and destroy on the proxies'
/// thread; throws LoadError for an unreadable token file, std::runtime_error when it cannot listen.
class ProxyTeamView {
 public:
  ProxyTeamView(const TeamViewOptions& options, const top::RapSpec& rap, const proxy::Proxy& proxy,
                Executor& executor, std::ostream& announce);
  ~ProxyTeamView();
  ProxyTeamView(const ProxyTeamView&) = delete;
  ProxyTeamView& operator=(const ProxyTeamView&) = delete;

 private:
  void refresh();  // on the proxies' thread

  const proxy::Proxy& proxy_;
  Executor& executor_;
  std::mutex mutex_;
  std::string latest_;  // guarded by mutex_: what a page that says hello gets
  std::unique_ptr<web::Server> server_;
  std::shared_ptr<bool> alive_ = std::make_shared<bool>(true);
};

}  // namespace rapteam::cli

#include "proxy_team_view.hpp"

#include <chrono>
#include <fstream>

#include <fmt/format.h>

#include <rapteam/web/assets.hpp>
#include <rapteam/web/roster_token.hpp>
#include <rapteam/web/team_view.hpp>

namespace rapteam::cli {

namespace {

/// How often the view is rebuilt on the proxies' thread (pages get it only when it changed).
constexpr auto kRefresh = std::chrono::milliseconds(250);

std::string token_for(const TeamViewOptions& options, const top::RapSpec& rap) {
  if (options.token_file.empty()) {
    return web::read_token_file(rap);
  }
  top::RapSpec from_option = rap;  // same rules as the roster's file; located at the RAP
  from_option.web_token_file = options.token_file;
  from_option.web_where = rap.where;
  return web::read_token_file(from_option);
}

}  // namespace

ProxyTeamView::ProxyTeamView(const TeamViewOptions& options, const top::RapSpec& rap,
                             const proxy::Proxy& proxy, Executor& executor, std::ostream& announce)
    : proxy_(proxy), executor_(executor) {
  web::ServerOptions server;
  server.address = options.address;
  server.port = options.port.value_or(0);
  server.token = token_for(options, rap);
  server.index = "team.html";
  const bool show_token = server.token.empty();
  refresh();
  web::Handlers handlers;
  handlers.message = [this](web::ClientId client, std::string_view text) {
    if (text.find("\"hello\"") != std::string_view::npos) {
      std::lock_guard lock(mutex_);
      server_->send(client, latest_);
    } else {
      server_->send(client, R"({"type":"refused","message":"the team view is read-only"})");
    }
  };
  server_ = std::make_unique<web::Server>(server, web::assets::common(), std::move(handlers));
  server_->start();
  const std::string url = server_->url("team.html");
  announce << "team view: "
           << (show_token
                   ? url
                   : url.substr(0, url.find("?token=")) + "?token=(the token in your token file)")
           << "\n"
           << std::flush;
  auto tick = [this, alive = std::weak_ptr<bool>(alive_)](auto& self) -> void {
    if (alive.expired()) {
      return;
    }
    refresh();
    executor_.schedule_after(kRefresh, [self] { self(self); });
  };
  executor_.schedule_after(kRefresh, [tick] { tick(tick); });
}

ProxyTeamView::~ProxyTeamView() {
  alive_.reset();
  server_->stop();
}

void ProxyTeamView::refresh() {
  std::string view = web::team_view_json(proxy_, to_seconds(executor_.now()));
  std::lock_guard lock(mutex_);
  if (view == latest_) {
    return;
  }
  latest_ = std::move(view);
  if (server_) {
    server_->broadcast(latest_);
  }
}

}  // namespace rapteam::cli

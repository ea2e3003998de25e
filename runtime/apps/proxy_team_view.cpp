#include "proxy_team_view.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <rapteam/core/did_you_mean.hpp>
#include <rapteam/web/assets.hpp>
#include <rapteam/web/roster_token.hpp>

namespace rapteam::cli {

namespace {

std::string token_for(const TeamViewOptions& options, const top::RapSpec& rap) {
  if (options.token_file.empty()) {
    return web::read_token_file(rap);
  }
  top::RapSpec from_option = rap;  // same rules as the roster's file; located at the RAP
  from_option.web_token_file = options.token_file;
  from_option.web_where = rap.where;
  return web::read_token_file(from_option);
}

std::string refusal(const std::string& why) {
  return nlohmann::json{{"type", "refused"}, {"message", why}}.dump();
}

}  // namespace

// One proxy's view: fed by its events, sent to the pages that show it.
struct ProxyTeamView::Feed final : proxy::EventObserver {
  ProxyTeamView* owner = nullptr;
  const proxy::Proxy* proxy = nullptr;  // set by serve()
  web::MessageLog messages;
  std::string latest;  // what a page that says hello gets
  std::set<web::ClientId> pages;
  bool due = false;  // a rebuild is posted

  void handled(const proxy::Event& event, const std::vector<Message>& sent) override {
    const double at = to_seconds(event.at);
    if (event.kind == proxy::Event::Kind::Message && event.message) {
      const Message& m = *event.message;
      messages.add(fmt::format("{:.1f} s {} -> {}: {}", at, m.from, m.to, to_string(m.type())));
    }
    for (const Message& m : sent) {
      messages.add(fmt::format("{:.1f} s {} -> {}: {}", at, m.from, m.to, to_string(m.type())));
    }
    // One rebuild for the inputs handled until the executor gets to it: a burst of events costs
    // one view, and a quiet team none.
    if (due || proxy == nullptr) {
      return;
    }
    due = true;
    owner->executor_.post([this, alive = std::weak_ptr<bool>(owner->alive_)] {
      if (!alive.expired()) {
        due = false;
        refresh();
      }
    });
  }

  void refresh() {
    std::string view = web::team_view_json(*proxy, to_seconds(owner->executor_.now()), &messages);
    if (view == latest) {
      return;
    }
    latest = std::move(view);
    for (const web::ClientId page : pages) {
      owner->server_->send(page, latest);
    }
  }
};

ProxyTeamView::ProxyTeamView(const TeamViewOptions& options, const top::Roster& roster,
                             const std::vector<std::string>& proxies, Executor& executor,
                             boost::asio::io_context& io)
    : options_(options), executor_(executor), io_(io), order_(proxies) {
  if (order_.empty()) {
    throw std::invalid_argument("a team view needs a proxy to show");
  }
  token_ = token_for(options_, *roster.find_rap(order_.front()));
  show_token_ = token_.empty();
  for (const auto& id : order_) {
    auto feed = std::make_unique<Feed>();
    feed->owner = this;
    feeds_.emplace(id, std::move(feed));
  }
}

ProxyTeamView::~ProxyTeamView() {
  alive_.reset();
  if (server_) {
    server_->stop();
  }
}

proxy::EventObserver* ProxyTeamView::observer(const std::string& id) {
  const auto it = feeds_.find(id);
  return it == feeds_.end() ? nullptr : it->second.get();
}

void ProxyTeamView::serve(const std::vector<const proxy::Proxy*>& proxies, std::ostream& announce) {
  for (const proxy::Proxy* p : proxies) {
    if (const auto it = feeds_.find(p->id()); it != feeds_.end()) {
      it->second->proxy = p;
      it->second->refresh();
    }
  }
  web::ServerOptions server;
  server.address = options_.address;
  server.port = options_.port.value_or(0);
  server.token = token_;
  server.index = "team.html";
  web::Handlers handlers;
  handlers.message = [this](web::ClientId client, std::string_view text) { hello(client, text); };
  handlers.closed = [this](web::ClientId client) { dropped(client); };
  server_ = std::make_unique<web::Server>(server, web::assets::common(), std::move(handlers), io_);
  server_->start();
  for (const auto& id : order_) {
    const std::string url = server_->url("team.html");
    const std::string base = url.substr(0, url.find("?token="));
    announce << "team view of " << id << ": " << base << "?proxy=" << id << "&token="
             << (show_token_ ? server_->token() : std::string("(the token in your token file)"))
             << "\n";
  }
  announce << std::flush;
}

// A page's hello names the proxy it shows ({"type":"hello","proxy":ID}; none: the first).
void ProxyTeamView::hello(web::ClientId client, std::string_view text) {
  const auto j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("type") || j["type"] != "hello") {
    server_->send(client, refusal("the team view is read-only"));
    return;
  }
  std::string id = order_.front();
  if (const auto it = j.find("proxy"); it != j.end() && it->is_string() && !it->empty()) {
    id = it->get<std::string>();
  }
  const auto feed = feeds_.find(id);
  if (feed == feeds_.end() || feed->second->proxy == nullptr) {
    const auto best = did_you_mean(id, order_);
    server_->send(client, refusal(fmt::format(
                              "no proxy '{}' runs here{} (here: {})", id,
                              best ? fmt::format("; did you mean '{}'?", *best) : std::string(),
                              fmt::join(order_, ", "))));
    return;
  }
  dropped(client);
  pages_[client] = feed->second.get();
  feed->second->pages.insert(client);
  server_->send(client,
                nlohmann::json{{"type", "proxies"}, {"proxies", order_}, {"shown", id}}.dump());
  server_->send(client, feed->second->latest);
}

void ProxyTeamView::dropped(web::ClientId client) {
  if (const auto it = pages_.find(client); it != pages_.end()) {
    it->second->pages.erase(client);
    pages_.erase(it);
  }
}

}  // namespace rapteam::cli

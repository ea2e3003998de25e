// The web server's implementation: Boost.Beast over one io_context, its own on a thread of its
// own or a program's. Sessions live only on that io_context's thread, so nothing here needs a
// lock but the client count. Every session holds the Impl (shared), so that a handler that runs
// after the Server is gone (on a program's io_context, which goes on) finds it still there; the
// Impl keeps its connections only weakly, and stop() closes them all, so that no cycle outlives it.
#include <atomic>
#include <deque>
#include <map>
#include <optional>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include <rapteam/web/server.hpp>

namespace rapteam::web {

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

constexpr std::string_view kCookie = "rapteam_token";
// A page that cannot keep up (this many frames waiting) is closed rather than let the server's
// memory grow without bound; it can reconnect and get the state again.
constexpr std::size_t kMaxQueuedFrames = 8192;
constexpr auto kHttpTimeout = std::chrono::seconds(30);

std::string cookie_value(std::string_view header, std::string_view name) {
  while (!header.empty()) {
    const auto semi = header.find(';');
    std::string_view part = header.substr(0, semi);
    header = semi == std::string_view::npos ? std::string_view{} : header.substr(semi + 1);
    while (!part.empty() && part.front() == ' ') {
      part.remove_prefix(1);
    }
    if (part.size() > name.size() && part.substr(0, name.size()) == name &&
        part[name.size()] == '=') {
      return std::string(part.substr(name.size() + 1));
    }
  }
  return {};
}

std::string refusal_page(std::string_view why) {
  return "<!doctype html><html><head><meta charset=\"utf-8\"><title>rapteam: sign-in "
         "needed</title></head><body><h1>Not signed in</h1><p id=\"refusal\">" +
         std::string(why) +
         "</p><p>Open the address rapteam printed when it started (it carries the token), or "
         "add <code>?token=TOKEN</code> with the token from the roster.</p></body></html>";
}

}  // namespace

class WsSession;

// What stop() closes: an HTTP connection or a page's WebSocket.
struct Connection {
  virtual ~Connection() = default;
  virtual void close() = 0;
};

// A task run every `period` on the server's thread, in step with the clock (no drift).
struct Ticker : std::enable_shared_from_this<Ticker> {
  Ticker(asio::io_context& io, std::chrono::milliseconds p, std::function<void()> t,
         const std::shared_ptr<const bool>& stopped)
      : timer(io), period(p), task(std::move(t)), stopped_(stopped) {
    timer.expires_after(period);
  }
  void arm() {
    timer.async_wait([self = shared_from_this()](beast::error_code ec) {
      // A wait that completed just before stop() cancelled it still finds the server stopped.
      if (ec || *self->stopped_) {
        return;
      }
      self->task();
      self->timer.expires_at(self->timer.expiry() + self->period);
      self->arm();
    });
  }
  asio::steady_timer timer;
  std::chrono::milliseconds period;
  std::function<void()> task;
  std::shared_ptr<const bool> stopped_;
};

struct Server::Impl : std::enable_shared_from_this<Server::Impl> {
  explicit Impl(asio::io_context* given)
      : owned(given == nullptr ? std::make_unique<asio::io_context>(1) : nullptr),
        io(given == nullptr ? *owned : *given),
        acceptor(io) {}
  ServerOptions options;
  std::map<std::string, Asset, std::less<>> assets;
  Handlers handlers;
  std::unique_ptr<asio::io_context> owned;  // null on a program's io_context
  asio::io_context& io;
  tcp::acceptor acceptor;
  std::thread thread;
  std::unordered_map<ClientId, std::shared_ptr<WsSession>> sessions;
  std::vector<std::weak_ptr<Connection>> connections;  // every one open, for stop()
  std::vector<std::shared_ptr<Ticker>> timers;
  std::atomic<std::size_t> open{0};
  ClientId next = 1;
  std::uint16_t port = 0;
  bool started = false;
  bool stop_called = false;  // by the Server's owner, on its thread
  // Set on the server's thread by stop(); shared with the tickers.
  std::shared_ptr<bool> stopped_flag = std::make_shared<bool>(false);
  bool stopped() const { return *stopped_flag; }

  void accept();
  void closed(ClientId id);
  void keep(const std::shared_ptr<Connection>& c) {
    std::erase_if(connections, [](const auto& w) { return w.expired(); });
    connections.push_back(c);
  }
  // Closes the listener, the tickers and every connection: on the server's thread.
  void shut() {
    *stopped_flag = true;
    beast::error_code ignored;
    acceptor.close(ignored);
    for (auto& t : timers) {
      t->timer.cancel();
    }
    for (auto& w : connections) {
      if (auto c = w.lock()) {
        c->close();
      }
    }
  }
  // Which sign-in a request carries: none, a wrong one, or the right one.
  enum class SignIn { missing, wrong, ok, viewer };
  SignIn check(std::string_view given) const {
    if (given.empty()) {
      return SignIn::missing;
    }
    // Both comparisons always run: the time says nothing of which token was close.
    const bool full = tokens_equal(given, options.token);
    const bool viewer = !options.viewer_token.empty() && tokens_equal(given, options.viewer_token);
    if (full) {
      return SignIn::ok;
    }
    return viewer ? SignIn::viewer : SignIn::wrong;
  }
};

class WsSession : public Connection, public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(std::shared_ptr<Server::Impl> server, ClientId id, tcp::socket socket, bool viewer)
      : server_(std::move(server)), id_(id), ws_(std::move(socket)), viewer_(viewer) {}

  void run(http::request<http::string_body> request) {
    server_->keep(shared_from_this());
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(server_->options.max_message_bytes);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
      if (ec || self->server_->stopped()) {
        return;
      }
      self->server_->sessions.emplace(self->id_, self);
      self->server_->open.fetch_add(1);
      self->accepted_ = true;
      if (self->server_->handlers.opened) {
        self->server_->handlers.opened(self->id_);
      }
      self->read();
    });
  }

  void send(std::shared_ptr<const std::string> text) {
    if (closing_) {
      return;
    }
    if (queue_.size() >= kMaxQueuedFrames) {
      close();
      return;
    }
    queue_.push_back(std::move(text));
    if (queue_.size() == 1) {
      write();
    }
  }

  void close() override {
    closing_ = true;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ignored);
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) {
        self->gone();
        return;
      }
      const std::string text = beast::buffers_to_string(self->buffer_.data());
      self->buffer_.consume(self->buffer_.size());
      if (self->viewer_) {
        self->send(std::make_shared<const std::string>(
            R"({"type":"refused","message":"this page is read-only: it signed in with the viewer token"})"));
      } else if (self->server_->handlers.message && !self->closing_ && !self->server_->stopped()) {
        self->server_->handlers.message(self->id_, text);
      }
      self->read();
    });
  }

  void write() {
    ws_.text(true);
    ws_.async_write(asio::buffer(*queue_.front()),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) {
                      if (ec) {
                        self->gone();
                        return;
                      }
                      self->queue_.pop_front();
                      if (!self->queue_.empty()) {
                        self->write();
                      }
                    });
  }

  void gone() {
    if (!accepted_ || reported_) {
      return;
    }
    reported_ = true;
    closing_ = true;
    server_->closed(id_);
  }

  std::shared_ptr<Server::Impl> server_;
  ClientId id_;
  websocket::stream<beast::tcp_stream> ws_;
  beast::flat_buffer buffer_;
  std::deque<std::shared_ptr<const std::string>> queue_;
  bool viewer_ = false;
  bool accepted_ = false;
  bool reported_ = false;
  bool closing_ = false;
};

class HttpSession : public Connection, public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(std::shared_ptr<Server::Impl> server, tcp::socket socket)
      : server_(std::move(server)), stream_(std::move(socket)) {}

  void close() override {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
    stream_.socket().close(ignored);
  }

  void read() {
    parser_.emplace();
    parser_->header_limit(16 * 1024);
    parser_->body_limit(16 * 1024);
    stream_.expires_after(kHttpTimeout);
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (ec || self->server_->stopped()) {
                         return;  // closed, timed out or not HTTP: nothing to answer
                       }
                       self->handle(self->parser_->release());
                     });
  }

 private:
  void handle(http::request<http::string_body> request) {
    const std::string_view target(request.target().data(), request.target().size());
    if (websocket::is_upgrade(request)) {
      const auto sign_in = server_->check(query_value(target, "token"));
      if (sign_in != Server::Impl::SignIn::ok && sign_in != Server::Impl::SignIn::viewer) {
        respond(request, http::status::unauthorized, "text/html; charset=utf-8",
                refusal_page(sign_in == Server::Impl::SignIn::missing ? "This page has no token."
                                                                      : "The token is wrong."),
                false);
        return;
      }
      stream_.expires_never();
      auto session = std::make_shared<WsSession>(server_, server_->next++, stream_.release_socket(),
                                                 sign_in == Server::Impl::SignIn::viewer);
      session->run(std::move(request));
      return;
    }
    if (request.method() != http::verb::get && request.method() != http::verb::head) {
      respond(request, http::status::method_not_allowed, "text/plain", "GET only\n", false);
      return;
    }
    const std::string from_query = query_value(target, "token");
    std::string given = from_query;
    if (given.empty()) {
      const auto cookie = request[http::field::cookie];
      given = cookie_value(std::string_view(cookie.data(), cookie.size()), kCookie);
    }
    const auto sign_in = server_->check(given);
    if (sign_in != Server::Impl::SignIn::ok && sign_in != Server::Impl::SignIn::viewer) {
      respond(request, http::status::unauthorized, "text/html; charset=utf-8",
              refusal_page(sign_in == Server::Impl::SignIn::missing ? "This page has no token."
                                                                    : "The token is wrong."),
              false);
      return;
    }
    std::string_view path = target.substr(0, target.find('?'));
    while (!path.empty() && path.front() == '/') {
      path.remove_prefix(1);
    }
    if (path.empty()) {
      path = server_->options.index;
    }
    const auto asset = server_->assets.find(path);
    if (asset == server_->assets.end()) {
      respond(request, http::status::not_found, "text/plain", "no such page\n", false);
      return;
    }
    set_cookie_value_ = from_query;
    respond(request, http::status::ok, asset->second.content_type, std::string(asset->second.body),
            !from_query.empty());
  }

  void respond(const http::request<http::string_body>& request, http::status status,
               std::string_view type, std::string body, bool set_cookie) {
    auto response = std::make_shared<http::response<http::string_body>>(status, request.version());
    response->set(http::field::server, "rapteam");
    response->set(http::field::content_type, std::string(type));
    response->set(http::field::cache_control, "no-store");
    // Nothing is fetched from anywhere but this server; the token in a URL goes nowhere else.
    response->set("Content-Security-Policy",
                  "default-src 'self'; connect-src 'self'; img-src 'self' data:; "
                  "style-src 'self' 'unsafe-inline'; frame-ancestors 'none'");
    response->set("Referrer-Policy", "no-referrer");
    response->set("X-Content-Type-Options", "nosniff");
    if (set_cookie) {
      response->set(http::field::set_cookie, std::string(kCookie) + "=" + set_cookie_value_ +
                                                 "; Path=/; HttpOnly; SameSite=Strict");
    }
    response->keep_alive(request.keep_alive());
    if (request.method() != http::verb::head) {
      response->body() = std::move(body);
    }
    response->prepare_payload();
    http::async_write(stream_, *response,
                      [self = shared_from_this(), response](beast::error_code ec, std::size_t) {
                        if (ec || !response->keep_alive()) {
                          beast::error_code ignored;
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->read();
                      });
  }

  std::shared_ptr<Server::Impl> server_;
  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::string set_cookie_value_;  // the token the page signed in with (full or viewer)
};

void Server::Impl::accept() {
  acceptor.async_accept(io, [self = shared_from_this()](beast::error_code ec, tcp::socket s) {
    if (ec) {
      return;  // closed by stop()
    }
    if (self->stopped()) {
      return;
    }
    auto session = std::make_shared<HttpSession>(self, std::move(s));
    self->keep(session);
    session->read();
    self->accept();
  });
}

void Server::Impl::closed(ClientId id) {
  if (sessions.erase(id) == 0) {
    return;
  }
  open.fetch_sub(1);
  if (handlers.closed && !stopped()) {
    handlers.closed(id);
  }
}

Server::Server(ServerOptions options, std::vector<Asset> assets, Handlers handlers)
    : Server(std::move(options), std::move(assets), std::move(handlers), nullptr) {}

Server::Server(ServerOptions options, std::vector<Asset> assets, Handlers handlers,
               boost::asio::io_context& io)
    : Server(std::move(options), std::move(assets), std::move(handlers), &io) {}

Server::Server(ServerOptions options, std::vector<Asset> assets, Handlers handlers,
               boost::asio::io_context* io)
    : impl_(std::make_shared<Impl>(io)) {
  if (options.token.empty()) {
    options.token = generate_token();
  }
  impl_->options = std::move(options);
  for (const auto& a : assets) {
    impl_->assets.emplace(std::string(a.path), a);
  }
  impl_->handlers = std::move(handlers);
}

Server::~Server() {
  stop();
}

void Server::start() {
  if (impl_->started) {
    return;
  }
  beast::error_code ec;
  const auto address = asio::ip::make_address(impl_->options.address, ec);
  if (ec) {
    throw std::runtime_error("the web server's address '" + impl_->options.address +
                             "' is not an IP address");
  }
  const tcp::endpoint endpoint(address, impl_->options.port);
  auto& acceptor = impl_->acceptor;
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) {
    acceptor.set_option(asio::socket_base::reuse_address(true), ec);
    acceptor.bind(endpoint, ec);
  }
  if (!ec) {
    acceptor.listen(asio::socket_base::max_listen_connections, ec);
  }
  if (ec) {
    throw std::runtime_error("the web server cannot listen on " + impl_->options.address + ":" +
                             std::to_string(impl_->options.port) + ": " + ec.message());
  }
  impl_->port = acceptor.local_endpoint().port();
  impl_->started = true;
  impl_->accept();
  if (impl_->owned) {
    impl_->thread = std::thread([impl = impl_] { impl->io.run(); });
  }
}

void Server::stop() {
  if (!impl_->started || impl_->stop_called) {
    return;
  }
  impl_->stop_called = true;
  if (!impl_->owned) {
    // On the program's thread (or with its io_context not running): closed now; the handlers
    // of what was closed run when the io_context runs again (or go with it), each holding the
    // Impl, and see it stopped.
    impl_->shut();
    impl_->sessions.clear();
    impl_->open.store(0);
    impl_->timers.clear();
    return;
  }
  asio::post(impl_->io, [impl = impl_] {
    impl->shut();
    impl->io.stop();
  });
  impl_->thread.join();
  // io.stop() left the handlers of the operations just closed queued in the io_context, each
  // holding its session, which holds the Impl, which owns the io_context: a cycle that would
  // outlive the Server. Run them now, on this thread (the server's is gone): they see their
  // operations aborted and let go.
  impl_->io.restart();
  impl_->io.poll();
  impl_->sessions.clear();
  impl_->open.store(0);
  impl_->timers.clear();
}

std::uint16_t Server::port() const {
  return impl_->port;
}
const std::string& Server::token() const {
  return impl_->options.token;
}

std::string Server::url(std::string_view page, bool viewer) const {
  if (viewer && impl_->options.viewer_token.empty()) {
    return {};
  }
  std::string host = impl_->options.address;
  if (host.find(':') != std::string::npos) {
    host = "[" + host + "]";
  }
  return "http://" + host + ":" + std::to_string(impl_->port) + "/" + std::string(page) +
         "?token=" + (viewer ? impl_->options.viewer_token : impl_->options.token);
}

void Server::send(ClientId client, std::string text) {
  auto shared = std::make_shared<const std::string>(std::move(text));
  asio::post(impl_->io, [impl = impl_, client, shared] {
    if (const auto it = impl->sessions.find(client); it != impl->sessions.end()) {
      it->second->send(shared);
    }
  });
}

void Server::broadcast(std::string text) {
  auto shared = std::make_shared<const std::string>(std::move(text));
  asio::post(impl_->io, [impl = impl_, shared] {
    for (auto& [id, s] : impl->sessions) {
      s->send(shared);
    }
  });
}

void Server::post(std::function<void()> task) {
  asio::post(impl_->io, [impl = impl_, task = std::move(task)] {
    if (!impl->stopped()) {
      task();
    }
  });
}

void Server::every(std::chrono::milliseconds period, std::function<void()> task) {
  asio::post(impl_->io, [impl = impl_, period, task = std::move(task)]() mutable {
    if (impl->stopped()) {
      return;
    }
    auto ticker = std::make_shared<Ticker>(impl->io, period, std::move(task), impl->stopped_flag);
    impl->timers.push_back(ticker);
    ticker->arm();
  });
}

std::size_t Server::clients() const {
  return impl_->open.load();
}

}  // namespace rapteam::web

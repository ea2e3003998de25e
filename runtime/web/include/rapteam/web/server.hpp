// A small HTTP and WebSocket server for the pages people use (issue 15): it serves static pages
// shipped in the program and carries a JSON API over one WebSocket per page
// (interfaces/web-api.md). Every request needs the sign-in token; nothing else is served.
//
// Boost.Beast lives only in the implementation (server.cpp): this header is cheap to include.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace boost::asio {
class io_context;  // Boost.Asio's; declared here so that this header stays cheap
}  // namespace boost::asio

namespace rapteam::web {

/// One static file a server ships: `path` without the leading slash ("chief.html"). Views: what
/// they point at (compiled-in pages, or a caller's string) must outlive the Server.
struct Asset {
  std::string_view path;
  std::string_view content_type;
  std::string_view body;
};

struct ServerOptions {
  /// Where to listen. Loopback by default: a page on another machine must be asked for.
  std::string address = "127.0.0.1";
  /// 0 picks a free port (read it back with Server::port()).
  std::uint16_t port = 0;
  /// The sign-in token; empty generates one (generate_token()).
  std::string token;
  /// A second, read-only token (empty: none): a page signed in with it sees everything the
  /// server sends but every message it sends is refused ({"type":"refused"}).
  std::string viewer_token;
  /// What "/" serves (after sign-in).
  std::string index = "index.html";
  /// A text frame larger than this closes its WebSocket (a page never sends more).
  std::size_t max_message_bytes = 64 * 1024;
};

/// Identifies one open WebSocket (one page); never reused within a server.
using ClientId = std::uint64_t;

/// Called on the server's thread (its own, or the thread that runs the io_context it was given),
/// one at a time, in the order things happened; never after stop().
struct Handlers {
  /// A signed-in page opened its WebSocket.
  std::function<void(ClientId)> opened;
  /// A text frame from a page.
  std::function<void(ClientId, std::string_view)> message;
  /// The page went away.
  std::function<void(ClientId)> closed;
};

/// The server runs on one io_context: by default one of its own, on one thread of its own; or,
/// constructed with one, on a program's (a proxy's: `rapteam proxy` runs its proxies and their
/// web pages on one io_context), whose thread is then the server's thread. The handlers run
/// there, and so do the tasks given to post() and every(). send() and broadcast() may be called
/// from any thread.
///
/// Sign-in: an HTTP request is served only if its query carries `token=TOKEN` or its cookie
/// `rapteam_token` does (a page signed in by URL gets the cookie, so that its scripts load);
/// a WebSocket upgrade only with `token=TOKEN` in its query. Tokens are compared in constant
/// time. Anything else gets 401 and a page that says so, and no data.
class Server {
 public:
  Server(ServerOptions options, std::vector<Asset> assets, Handlers handlers);
  /// A server on `io` (which must outlive every handler the server queued on it: destroy the
  /// io_context after the server, as its owner does when it returns). start() starts no thread;
  /// stop() and the destructor must run on io's thread or while io is not running.
  Server(ServerOptions options, std::vector<Asset> assets, Handlers handlers,
         boost::asio::io_context& io);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds and listens, then serves on the server's thread. Throws std::runtime_error naming the
  /// address when it cannot bind.
  void start();
  /// Closes the listener and every connection (pages and HTTP requests alike), and with a thread
  /// of its own joins it. After it no handler and no task of post() or every() runs. Idempotent;
  /// the destructor calls it.
  void stop();

  [[nodiscard]] std::uint16_t port() const;
  [[nodiscard]] const std::string& token() const;
  /// http://ADDRESS:PORT/PAGE?token=TOKEN: what a person opens (with the viewer token: a
  /// read-only page; empty if there is none).
  [[nodiscard]] std::string url(std::string_view page = {}, bool viewer = false) const;

  /// Sends a text frame to one page; a page that is gone is ignored. Frames to one page keep
  /// their order.
  void send(ClientId client, std::string text);
  /// Sends a text frame to every open page.
  void broadcast(std::string text);
  /// Runs `task` on the server's thread.
  void post(std::function<void()> task);
  /// Runs `task` on the server's thread every `period` until stop().
  void every(std::chrono::milliseconds period, std::function<void()> task);
  /// Pages with an open WebSocket (read on any thread; a snapshot).
  [[nodiscard]] std::size_t clients() const;

  struct Impl;  // server.cpp's (named here so that its sessions can refer to it)

 private:
  Server(ServerOptions options, std::vector<Asset> assets, Handlers handlers,
         boost::asio::io_context* io);
  std::shared_ptr<Impl> impl_;
};

/// 32 hex digits from the operating system's random source (std::random_device).
std::string generate_token();

/// True when `a` and `b` are equal; the time taken depends only on their lengths, never on
/// where they differ.
bool tokens_equal(std::string_view a, std::string_view b);

/// The value of `name` in the query of an HTTP target ("/x?a=1&token=T" -> "T"), if present.
/// Values are taken as they are (tokens are hex; nothing is percent-decoded).
std::string query_value(std::string_view target, std::string_view name);

}  // namespace rapteam::web

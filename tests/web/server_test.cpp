// The web server's sign-in (issue 15): without the token, or with a wrong one, a request gets
// 401 and no page, and a WebSocket cannot open; with it, the page and the socket work.
#include <fstream>
#include <thread>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <gtest/gtest.h>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/web/assets.hpp>
#include <rapteam/web/roster_token.hpp>
#include <rapteam/web/server.hpp>

#include "ws_client.hpp"

namespace rapteam::web::testing {
namespace {

namespace http = boost::beast::http;

http::response<http::string_body> get(std::uint16_t port, const std::string& target) {
  boost::asio::io_context io;
  boost::beast::tcp_stream stream(io);
  stream.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  http::request<http::string_body> request(http::verb::get, target, 11);
  request.set(http::field::host, "127.0.0.1");
  http::write(stream, request);
  boost::beast::flat_buffer buffer;
  http::response<http::string_body> response;
  http::read(stream, buffer, response);
  return response;
}

Server make_server(Handlers handlers = {}) {
  ServerOptions options;
  options.token = "0123456789abcdef";
  options.index = "team.html";
  return Server(options, assets::common(), std::move(handlers));
}

TEST(WebServer, TokensCompareEqualOnlyWhenEqual) {
  EXPECT_TRUE(tokens_equal("abc", "abc"));
  EXPECT_FALSE(tokens_equal("abc", "abd"));
  EXPECT_FALSE(tokens_equal("abc", "abcd"));
  EXPECT_FALSE(tokens_equal("", "a"));
  EXPECT_EQ(generate_token().size(), 32u);
  EXPECT_NE(generate_token(), generate_token());
}

TEST(WebServer, QueryValueFindsTheNamedParameter) {
  EXPECT_EQ(query_value("/x?a=1&token=T", "token"), "T");
  EXPECT_EQ(query_value("/x?token=", "token"), "");
  EXPECT_EQ(query_value("/x", "token"), "");
  EXPECT_EQ(query_value("/x?mytoken=1", "token"), "");
}

TEST(WebServer, APageWithoutTheTokenOrWithAWrongOneGets401AndNoPage) {
  Server server = make_server();
  server.start();
  const auto none = get(server.port(), "/team.html");
  EXPECT_EQ(none.result(), http::status::unauthorized);
  EXPECT_NE(none.body().find("This page has no token."), std::string::npos);
  EXPECT_EQ(none.body().find("Team view"), std::string::npos);
  const auto wrong = get(server.port(), "/team.html?token=0123456789abcdeX");
  EXPECT_EQ(wrong.result(), http::status::unauthorized);
  EXPECT_NE(wrong.body().find("The token is wrong."), std::string::npos);
  const auto right = get(server.port(), "/team.html?token=0123456789abcdef");
  EXPECT_EQ(right.result(), http::status::ok);
  EXPECT_NE(right.body().find("Team view"), std::string::npos);
  EXPECT_EQ(get(server.port(), "/nothing?token=0123456789abcdef").result(),
            http::status::not_found);
}

TEST(WebServer, AWebSocketOpensOnlyWithTheToken) {
  std::string received;
  Handlers handlers;
  Server* self = nullptr;
  handlers.message = [&](ClientId client, std::string_view text) {
    self->send(client, "echo " + std::string(text));
  };
  Server server = make_server(std::move(handlers));
  self = &server;
  server.start();
  boost::asio::io_context io;
  int refused = 0;
  auto wrong = std::make_shared<WsClient>(io, server.port(), "/ws?token=wrong");
  wrong->start([&](bool ok) { refused += ok ? 0 : 1; }, {});
  auto none = std::make_shared<WsClient>(io, server.port(), "/ws");
  none->start([&](bool ok) { refused += ok ? 0 : 1; }, {});
  auto right = std::make_shared<WsClient>(io, server.port(), "/ws?token=0123456789abcdef");
  right->start(
      [&](bool ok) {
        ASSERT_TRUE(ok);
        right->send("hi");
      },
      [&](const std::string& text) {
        received = text;
        right->close();
      });
  // Ends when every socket is closed or refused; bounded in any case.
  io.run_for(std::chrono::seconds(20));
  EXPECT_EQ(refused, 2);
  EXPECT_EQ(received, "echo hi");
}

// `rapteam proxy` runs its web pages on the io_context of its proxies: the handlers run on the
// thread that runs it, and once stopped the server calls no handler and accepts nothing more,
// while the io_context goes on.
TEST(WebServer, OnAGivenIoContextItServesOnThatThreadAndAfterStopCallsNoHandler) {
  boost::asio::io_context io;
  ServerOptions options;
  options.token = "0123456789abcdef";
  options.index = "team.html";
  std::thread::id handled_on;
  int messages = 0;
  Handlers handlers;
  Server* self = nullptr;
  handlers.message = [&](ClientId client, std::string_view text) {
    handled_on = std::this_thread::get_id();
    ++messages;
    self->send(client, "echo " + std::string(text));
  };
  Server server(options, assets::common(), std::move(handlers), io);
  self = &server;
  server.start();
  std::string received;
  auto page = std::make_shared<WsClient>(io, server.port(), "/ws?token=0123456789abcdef");
  page->start(
      [&](bool ok) {
        ASSERT_TRUE(ok);
        page->send("hi");
      },
      [&](const std::string& text) {
        received = text;
        server.stop();  // on the io_context's thread, a page still open
        page->send("after stop");
      });
  // Ends once the stopped server's connections closed; bounded in any case.
  io.run_for(std::chrono::seconds(20));
  EXPECT_EQ(received, "echo hi");
  EXPECT_EQ(handled_on, std::this_thread::get_id());
  EXPECT_EQ(messages, 1);
  EXPECT_EQ(server.clients(), 0U);
  io.restart();
  int answers = 0;
  bool opened = false;
  auto late = std::make_shared<WsClient>(io, server.port(), "/ws?token=0123456789abcdef");
  late->start(
      [&](bool ok) {
        ++answers;
        opened = ok;
      },
      {});
  io.run_for(std::chrono::seconds(20));
  EXPECT_EQ(answers, 1);
  EXPECT_FALSE(opened);
}

TEST(WebRosterToken, TheTokenIsTheFileFirstLineAndAMissingFileIsALocatedError) {
  top::RapSpec chief;
  chief.id = "chief";
  EXPECT_EQ(read_token_file(chief), "");  // no <Web>: the program picks the token
  chief.web_where = SourceLocation{"r.xml", 3, 46};
  const std::string file = ::testing::TempDir() + "rapteam-web-token-test.token";
  {
    std::ofstream out(file);
    out << "s3cret-token\r\nsecond line\n";
  }
  chief.web_token_file = file;
  EXPECT_EQ(read_token_file(chief), "s3cret-token");
  chief.web_token_file = file + ".absent";
  try {
    (void)read_token_file(chief);
    ADD_FAILURE() << "a missing token file was accepted";
  } catch (const LoadError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1U);
    EXPECT_EQ(
        e.diagnostics().front().str(),
        "r.xml:3:46: error: RAP 'chief': its web token file '" + file + ".absent' cannot be read");
  }
  {
    std::ofstream out(file);  // empty
  }
  chief.web_token_file = file;
  EXPECT_THROW((void)read_token_file(chief), LoadError);
  std::remove(file.c_str());
}

}  // namespace
}  // namespace rapteam::web::testing

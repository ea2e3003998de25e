// The remote-RAP adapter (runtime/net/remote/) against clients on loopback, with a fake proxy
// behind it and the simulated clock for every deadline it keeps: the RAP protocol over WebSocket,
// the hello deadline and the cap on connections awaiting hello, and which of two connections of
// one RAP goes on (interfaces/rap-protocol.md, "One connection per RAP").
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/net/remote_rap.hpp>

#include "../recording_log.hpp"
#include "rap_test_client.hpp"

namespace rapteam::net {
namespace {

using nlohmann::json;
using testing::RapTestClient;
using Over = RapTestClient::Over;
using namespace std::chrono_literals;

constexpr const char* kKey = "k3y-for-tests-only-5e2a";

/// The proxy's side as the adapter sees it: every call recorded.
class FakeContext final : public RapContext {
 public:
  explicit FakeContext(Executor& executor) : executor_(executor) {}
  const RapId& rap() const override { return id_; }
  TimePoint now() const override { return executor_.now(); }
  Executor& executor() override { return executor_; }
  void observe(Belief) override {}
  void answer(OfferId offer, bool accept) override { answers.emplace_back(offer, accept); }
  void progress(const RoleRef& role, double fraction) override {
    progressed.emplace_back(role.str(), fraction);
  }
  void done(const RoleRef& role) override { finished.push_back(role.str()); }
  void give_up(const RoleRef& role, std::string) override { given_up.push_back(role.str()); }
  void report_capability(std::string, double) override {}
  void report_state(std::vector<Field>) override {}
  void failed(std::string) override {}
  void assign(const RoleRef&, const RapId&) override {}
  void drop(const RoleRef&) override {}
  void decide(const std::string&, std::optional<Termination>) override {}
  std::vector<TeammateView> teammates(const RoleRef&) const override { return {}; }

  std::vector<std::pair<OfferId, bool>> answers;
  std::vector<std::pair<std::string, double>> progressed;
  std::vector<std::string> finished;
  std::vector<std::string> given_up;

 private:
  Executor& executor_;
  RapId id_ = "brigade-1";
};

RoleInfo fight_fire() {
  RoleInfo r;
  r.role = {"Fight Fire[location=b3]", "Primary"};
  r.name = "FightFire";
  r.capability = "FightFire";
  r.plan_template = "Fight Fire";
  return r;
}
const json kRoleRef = {{"plan", "Fight Fire[location=b3]"}, {"label", "Primary"}};

class RemoteRapServer : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("rapteam-remote-rap-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "brigade-1.key") << kKey << "\n";
    spec_.id = "brigade-1";
    top::RemoteRapSpec remote;
    remote.port = 0;
    remote.websocket_port = 0;
    remote.key_file = (dir_ / "brigade-1.key").string();
    remote.hello_deadline = 5s;
    remote.silent_after = 10s;
    spec_.remote = remote;
  }
  void TearDown() override {
    clients_.clear();
    adapter_.reset();
    std::filesystem::remove_all(dir_);
  }

  void start(Executor* connection_clock = nullptr) {
    adapter_ = make_remote_rap(spec_, io_, log_, connection_clock);
    adapter_->attach(context_);
    tcp_port_ = port_from_log("remote RAP server listening on ");
    ws_port_ = port_from_log("remote RAP WebSocket server listening on ");
  }

  std::uint16_t port_from_log(const std::string& what) {
    const std::regex listening(what + "[0-9.]+:([0-9]+)");
    for (const auto& line : log_.lines) {
      std::smatch m;
      if (std::regex_search(line, m, listening)) {
        return static_cast<std::uint16_t>(std::stoi(m[1].str()));
      }
    }
    ADD_FAILURE() << "nothing logged '" << what << "'";
    return 0;
  }

  std::shared_ptr<RapTestClient> connect(Over over, bool handshake = true) {
    auto c = std::make_shared<RapTestClient>(io_, over);
    EXPECT_TRUE(c->connect(over == Over::Tcp ? tcp_port_ : ws_port_, handshake));
    clients_.push_back(c);
    return c;
  }

  /// A connection that said hello with `key`; the reply comes back.
  std::optional<json> hello(RapTestClient& c, const std::string& key = kKey) {
    return c.request({{"type", "hello"}, {"protocol", 1}, {"rap", "brigade-1"}, {"key", key}}, 1);
  }

  std::shared_ptr<RapTestClient> welcomed(Over over) {
    auto c = connect(over);
    const auto reply = hello(*c);
    EXPECT_TRUE(reply && (*reply)["type"] == "welcome") << (reply ? reply->dump() : "closed");
    return c;
  }

  /// Whether `c` is still served: a ping is answered (pong when welcomed, else "say hello first").
  static bool answers_ping(RapTestClient& c, std::uint64_t id) {
    const auto reply = c.request({{"type", "ping"}}, id);
    return reply && (*reply)["re"] == id;
  }

  boost::asio::io_context io_;
  comm::SimulatedExecutor clock_;
  FakeContext context_{clock_};
  comm::SimulatedExecutor network_clock_;  // the real clock of a proxy whose team time is faster
  testing::RecordingLog log_;
  top::RapSpec spec_;
  std::unique_ptr<RapAdapter> adapter_;
  std::uint16_t tcp_port_ = 0;
  std::uint16_t ws_port_ = 0;
  std::vector<std::shared_ptr<RapTestClient>> clients_;
  std::filesystem::path dir_;
};

TEST_F(RemoteRapServer, OverWebSocketABrigadeGoesThroughHelloOfferAcceptProgressAndDone) {
  start();
  auto brigade = connect(Over::WebSocket);
  const auto welcome = hello(*brigade);
  ASSERT_TRUE(welcome);
  EXPECT_EQ((*welcome)["type"], "welcome");
  EXPECT_EQ((*welcome)["re"], 1);
  EXPECT_EQ((*welcome)["resumed"], false);
  EXPECT_TRUE(log_.contains("remote RAP connected from 127.0.0.1:"));
  EXPECT_TRUE(log_.contains("over WebSocket"));

  adapter_->offer(7, fight_fire());
  const auto offer = brigade->next();
  ASSERT_TRUE(offer);
  EXPECT_EQ((*offer)["type"], "offer");
  EXPECT_EQ((*offer)["offer"], 7);
  EXPECT_EQ((*offer)["role"]["label"], "Primary");

  const auto ok = brigade->request({{"type", "answer"}, {"offer", 7}, {"accept", true}}, 2);
  ASSERT_TRUE(ok);
  EXPECT_EQ((*ok)["type"], "ok");
  EXPECT_EQ((*ok)["re"], 2);
  EXPECT_EQ(context_.answers, (std::vector<std::pair<OfferId, bool>>{{7, true}}));

  adapter_->assigned(fight_fire());
  const auto assigned = brigade->next();
  ASSERT_TRUE(assigned);
  EXPECT_EQ((*assigned)["type"], "assigned");

  const auto progressed =
      brigade->request({{"type", "progress"}, {"role", kRoleRef}, {"fraction", 0.5}}, 3);
  ASSERT_TRUE(progressed);
  EXPECT_EQ((*progressed)["type"], "ok");
  ASSERT_EQ(context_.progressed.size(), 1u);
  EXPECT_EQ(context_.progressed[0].second, 0.5);

  const auto done = brigade->request({{"type", "done"}, {"role", kRoleRef}}, 4);
  ASSERT_TRUE(done);
  EXPECT_EQ((*done)["type"], "ok");
  EXPECT_EQ(context_.finished, std::vector<std::string>{"Fight Fire[location=b3]/Primary"});

  // Errors are messages over WebSocket too, and the connection stays.
  const auto again = brigade->request({{"type", "done"}, {"role", kRoleRef}}, 5);
  ASSERT_TRUE(again);
  EXPECT_EQ((*again)["type"], "error");
  EXPECT_TRUE(answers_ping(*brigade, 6));
}

TEST_F(RemoteRapServer, OverWebSocketAWrongKeyIsRefusedAndTheRightOneStillGetsIn) {
  start();
  auto intruder = connect(Over::WebSocket);
  const auto refused = hello(*intruder, "not-the-key-at-all");
  ASSERT_TRUE(refused);
  EXPECT_EQ((*refused)["type"], "error");
  EXPECT_NE((*refused)["reason"].get<std::string>().find("wrong key"), std::string::npos);
  EXPECT_TRUE(intruder->wait_closed());
  for (const auto& line : log_.lines) {
    EXPECT_EQ(line.find("not-the-key-at-all"), std::string::npos) << line;
    EXPECT_EQ(line.find(kKey), std::string::npos) << line;
  }
  EXPECT_TRUE(answers_ping(*welcomed(Over::WebSocket), 2));
}

TEST_F(RemoteRapServer, OverWebSocketAMalformedMessageClosesOnlyThatConnection) {
  start();
  auto brigade = welcomed(Over::WebSocket);
  auto tcp_neighbour = connect(Over::Tcp);
  struct Bad {
    std::string text;
    bool binary;
  };
  const std::vector<Bad> bad = {
      {R"({"type":"ping","id":2)", false},
      {"[1,2]", false},
      {R"({"type":"ping","id":2})", true},  // binary: not the protocol
      {std::string(65537, ' ') + "{}", false},
      {R"({"type":"ping","id":2,"x":)" + std::string(8, '[') + "1" + std::string(8, ']') + "}",
       false}};
  for (const Bad& b : bad) {
    auto c = connect(Over::WebSocket);
    ASSERT_TRUE(answers_ping(*c, 1));  // served: "say hello first"
    c->send_raw(b.text, b.binary);
    EXPECT_TRUE(c->wait_closed()) << b.text.substr(0, 30);
    EXPECT_EQ(c->unread(), 0u) << "the proxy answered " << b.text.substr(0, 30);
  }
  // The welcomed one goes on, and so does a TCP connection of its own.
  EXPECT_TRUE(answers_ping(*brigade, 2));
  EXPECT_TRUE(answers_ping(*tcp_neighbour, 1));
}

// rapteam proxy --time-scale runs the team's clock faster than the real one; the hello deadline
// is the network's business and keeps the real clock (at rapteam run --processes' scale, 5 s of
// team time was 8 ms: a slow machine's remote RAPs were closed before they could say hello).
TEST_F(RemoteRapServer, TheHelloDeadlineRunsOnTheConnectionClockWhenOneIsGiven) {
  start(&network_clock_);
  auto tcp = connect(Over::Tcp);
  ASSERT_TRUE(answers_ping(*tcp, 1));
  clock_.run_for(60s);  // a minute of team time: still open
  ASSERT_TRUE(answers_ping(*tcp, 2));
  network_clock_.run_for(5100ms);
  const auto last = tcp->next();
  ASSERT_TRUE(last);
  EXPECT_EQ((*last)["reason"], "no hello within 5s");
  EXPECT_TRUE(tcp->wait_closed());
  // A RAP that says hello in time is welcomed as on the proxy's clock.
  auto in_time = welcomed(Over::Tcp);
  network_clock_.run_for(60s);
  EXPECT_TRUE(answers_ping(*in_time, 2));
}

TEST_F(RemoteRapServer, AConnectionThatNeverSaysHelloIsClosedAtTheHelloDeadline) {
  start();
  auto tcp = connect(Over::Tcp);
  auto ws = connect(Over::WebSocket);
  auto no_handshake = connect(Over::WebSocket, false);  // TCP to the WebSocket port, no upgrade
  // Accepted: a request before hello is an error, and the connection stays.
  ASSERT_TRUE(answers_ping(*tcp, 1));
  ASSERT_TRUE(answers_ping(*ws, 1));
  clock_.run_for(4900ms);
  ASSERT_TRUE(answers_ping(*tcp, 2));
  ASSERT_TRUE(answers_ping(*ws, 2));
  clock_.run_for(200ms);
  for (const auto& c : {tcp, ws}) {
    const auto last = c->next();
    ASSERT_TRUE(last);
    EXPECT_EQ((*last)["type"], "error");
    EXPECT_EQ((*last)["re"], nullptr);
    EXPECT_EQ((*last)["reason"], "no hello within 5s");
    EXPECT_TRUE(c->wait_closed());
  }
  EXPECT_TRUE(no_handshake->wait_closed());
  EXPECT_TRUE(log_.contains("closed: no hello within 5s"));
  // A RAP that says hello in time is not closed by it.
  auto in_time = welcomed(Over::Tcp);
  clock_.run_for(60s);
  EXPECT_TRUE(answers_ping(*in_time, 2));
}

TEST_F(RemoteRapServer, ConnectionsAwaitingHelloAreCappedAndOneOverTheCapIsClosedAtOnce) {
  spec_.remote->max_awaiting_hello = 3;
  start();
  std::vector<std::shared_ptr<RapTestClient>> waiting;
  for (int i = 0; i < 3; ++i) {
    waiting.push_back(connect(i % 2 == 0 ? Over::Tcp : Over::WebSocket));
    ASSERT_TRUE(answers_ping(*waiting.back(), 1));
  }
  auto over = connect(Over::Tcp);
  EXPECT_TRUE(over->wait_closed());
  EXPECT_EQ(over->unread(), 0u);
  EXPECT_TRUE(log_.contains("3 connection(s) await their hello already"));
  // A welcome frees a place; the ones waiting are untouched.
  ASSERT_TRUE(hello(*waiting[0]));
  auto next = connect(Over::Tcp);
  EXPECT_TRUE(answers_ping(*next, 1));
  EXPECT_TRUE(answers_ping(*waiting[1], 2));
}

TEST_F(RemoteRapServer, ASecondConnectionIsRefusedWhileTheFirstIsHeardFrom) {
  start();
  auto first = welcomed(Over::Tcp);
  clock_.run_for(9s);
  ASSERT_TRUE(answers_ping(*first, 2));  // heard from at 9 s
  clock_.run_for(9s);                    // quiet for 9 s of the 10
  auto second = connect(Over::WebSocket);
  const auto refused = hello(*second);
  ASSERT_TRUE(refused);
  EXPECT_EQ((*refused)["type"], "error");
  EXPECT_NE((*refused)["reason"].get<std::string>().find("connected already"), std::string::npos);
  EXPECT_TRUE(second->wait_closed());
  EXPECT_TRUE(answers_ping(*first, 3));
}

TEST_F(RemoteRapServer, ASilentConnectionIsReplacedByAHelloWithTheRightKey) {
  start();
  auto old = welcomed(Over::Tcp);
  adapter_->offer(1, fight_fire());
  ASSERT_TRUE(old->next());  // the offer
  ASSERT_TRUE(old->request({{"type", "answer"}, {"offer", 1}, {"accept", true}}, 2));
  adapter_->assigned(fight_fire());
  ASSERT_TRUE(old->next());  // assigned
  adapter_->offer(2, fight_fire());
  ASSERT_TRUE(old->next());  // an offer still open
  // Then nothing from it (half-open: its RAP's machine went away, TCP has not noticed).
  clock_.run_for(10s);
  auto fresh = connect(Over::WebSocket);
  const auto welcome = hello(*fresh);
  ASSERT_TRUE(welcome);
  ASSERT_EQ((*welcome)["type"], "welcome") << welcome->dump();
  EXPECT_EQ((*welcome)["resumed"], true);
  ASSERT_EQ((*welcome)["roles"].size(), 1u);
  EXPECT_EQ((*welcome)["roles"][0]["label"], "Primary");
  ASSERT_EQ((*welcome)["offers"].size(), 1u);
  EXPECT_EQ((*welcome)["offers"][0]["offer"], 2);
  EXPECT_TRUE(old->wait_closed());
  EXPECT_TRUE(log_.contains("replaced by one from"));
  // The session went on without a break: no grace period, nothing given back.
  clock_.run_for(120s);
  EXPECT_TRUE(context_.given_up.empty());
  EXPECT_TRUE(answers_ping(*fresh, 2));
  const auto progressed =
      fresh->request({{"type", "progress"}, {"role", kRoleRef}, {"fraction", 0.25}}, 3);
  ASSERT_TRUE(progressed);
  EXPECT_EQ((*progressed)["type"], "ok");
}

TEST_F(RemoteRapServer, AWrongKeyNeverDisplacesTheConnectionHowSilentSoEver) {
  start();
  auto first = welcomed(Over::Tcp);
  clock_.run_for(60s);
  for (const auto over : {Over::Tcp, Over::WebSocket}) {
    auto intruder = connect(over);
    const auto refused = hello(*intruder, "guess");
    ASSERT_TRUE(refused);
    EXPECT_NE((*refused)["reason"].get<std::string>().find("wrong key"), std::string::npos);
    EXPECT_TRUE(intruder->wait_closed());
  }
  EXPECT_TRUE(answers_ping(*first, 2));
  EXPECT_FALSE(log_.contains("replaced"));
}

}  // namespace
}  // namespace rapteam::net

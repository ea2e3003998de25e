// The voting page's assets, and its load test (issue 15): 1,000 WebSocket voters on loopback
// connect, then vote (one every 3 ms) in one voting period; every vote is counted exactly once, and
// each reaches another client. The latency from a vote to its appearance on that client is reported
// (p50, p99; the target is p99 < 1 s), never asserted: speed is not a unit test's business. Bounded
// in count and time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include <boost/asio/steady_timer.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <rapteam/sdv_cli/vote_page.hpp>
#include <rapteam/sdv_cli/vote_server.hpp>

#include "ws_client.hpp"

namespace rapteam::web::testing {
namespace {

using Clock = std::chrono::steady_clock;

// The image the page shows is served from the caller's string, not from a copy that died when
// the assets were made (the crowd proxy's and rapteam vote's pages read freed memory for /image).
TEST(VotePage, TheImageAssetIsAViewOfTheCallersImage) {
  const std::string type = "image/svg+xml";
  const std::string image = "<svg xmlns='http://www.w3.org/2000/svg' width='320' height='240'>" +
                            std::string(200, ' ') + "</svg>";
  const auto assets = sdv_cli::VotePage::assets(type, image);
  const auto it = std::find_if(assets.begin(), assets.end(),
                               [](const web::Asset& a) { return a.path == "image"; });
  ASSERT_NE(it, assets.end());
  EXPECT_EQ(it->body.data(), image.data());
  EXPECT_EQ(it->body, image);
  EXPECT_EQ(it->content_type.data(), type.data());
}

TEST(VoteLoad, AThousandVotersEachCountedOnceAndSeenByAnotherClient) {
  constexpr int kVoters = 1000;
  sdv_cli::VoteOptions options;
  options.question = "load";
  options.image = "<svg xmlns='http://www.w3.org/2000/svg'/>";
  options.image_type = "image/svg+xml";
  options.period_s = 12.0;  // long enough to connect everyone on a loaded machine
  options.crowd.session.grid.width = 320;
  options.crowd.session.grid.height = 240;
  options.crowd.session.grid.cols = 64;
  options.crowd.session.grid.rows = 48;
  options.crowd.session.covariance = sdv::Covariance::isotropic(10.0);
  sdv_cli::VoteServer server(options);
  const std::uint16_t port = server.server().port();
  const std::string target = "/ws?token=" + server.server().token();

  boost::asio::io_context io;
  std::map<std::string, Clock::time_point> sent;
  std::map<std::string, Clock::time_point> seen;
  std::size_t duplicates = 0;
  int connected = 0;
  const auto began = Clock::now();
  auto all_connected = began;
  int failed = 0;

  // The observer: another client, which only watches.
  auto observer = std::make_shared<WsClient>(io, port, target);
  observer->start([&](bool ok) { failed += ok ? 0 : 1; },
                  [&](const std::string& text) {
                    if (text.find("\"votels\"") == std::string::npos) {
                      return;
                    }
                    const auto j = nlohmann::json::parse(text, nullptr, false);
                    if (j.is_discarded() || j.value("type", "") != "votels") {
                      return;
                    }
                    const auto now = Clock::now();
                    for (const auto& v : j["votels"]) {
                      if (!seen.emplace(v["voter"].get<std::string>(), now).second) {
                        ++duplicates;
                      }
                    }
                    if (seen.size() >= kVoters) {
                      io.stop();
                    }
                  });

  std::vector<std::shared_ptr<WsClient>> voters;
  voters.reserve(kVoters);
  // Once everyone is connected, the votes come in spread over 3 s of the period, one every 3 ms,
  // as a crowd's clicks would.
  std::vector<std::unique_ptr<boost::asio::steady_timer>> timers;
  auto start_voting = [&] {
    for (int i = 0; i < kVoters; ++i) {
      auto timer =
          std::make_unique<boost::asio::steady_timer>(io, std::chrono::milliseconds(3 * i));
      timer->async_wait([&, i](boost::system::error_code ec) {
        if (ec) {
          return;
        }
        const std::string name = "v" + std::to_string(i);
        sent[name] = Clock::now();
        voters[static_cast<std::size_t>(i)]->send(nlohmann::json{
            {"type", "vote"},
            {"x", 20.0 + (i % 10) * 2.0},
            {"y", 20.0 + (i % 7) * 2.0}}.dump());
      });
      timers.push_back(std::move(timer));
    }
  };
  for (int i = 0; i < kVoters; ++i) {
    auto client = std::make_shared<WsClient>(io, port, target);
    const std::string name = "v" + std::to_string(i);
    std::weak_ptr<WsClient> weak = client;
    client->start(
        [&, weak, name](bool ok) {
          if (!ok) {
            ++failed;
            return;
          }
          auto c = weak.lock();
          c->send(nlohmann::json{{"type", "join"}, {"voter", name}}.dump());
          if (++connected == kVoters) {
            all_connected = Clock::now();
            start_voting();
          }
        },
        {});  // voters read and drop what they receive
    voters.push_back(std::move(client));
  }
  io.run_for(std::chrono::seconds(60));
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(connected, kVoters);
  EXPECT_EQ(duplicates, 0u);
  ASSERT_EQ(seen.size(), static_cast<std::size_t>(kVoters)) << "votels the observer saw";

  ASSERT_TRUE(server.wait_done(std::chrono::seconds(60)));
  const auto results = server.results();
  ASSERT_EQ(results.size(), 1u);
  const auto& outcome = results[0].outcome;
  EXPECT_EQ(outcome.votels.size(), static_cast<std::size_t>(kVoters));
  ASSERT_EQ(outcome.voters.size(), static_cast<std::size_t>(kVoters));
  std::set<std::string> names;
  for (const auto& v : outcome.voters) {
    EXPECT_EQ(v.votels, 1) << v.voter;
    names.insert(v.voter);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kVoters));
  EXPECT_EQ(server.accepted(), static_cast<std::uint64_t>(kVoters));
  EXPECT_EQ(server.refused(), 0u);

  std::vector<double> latency_ms;
  for (const auto& [voter, at] : seen) {
    latency_ms.push_back(std::chrono::duration<double, std::milli>(at - sent.at(voter)).count());
  }
  std::sort(latency_ms.begin(), latency_ms.end());
  const double p50 = latency_ms[latency_ms.size() / 2];
  const double p99 = latency_ms[latency_ms.size() * 99 / 100];
  std::printf(
      "vote to another client, %d voters: p50 %.1f ms, p99 %.1f ms, max %.1f ms "
      "(all connected after %.1f ms)\n",
      kVoters, p50, p99, latency_ms.back(),
      std::chrono::duration<double, std::milli>(all_connected - began).count());
  RecordProperty("p50_ms", std::to_string(p50));
  RecordProperty("p99_ms", std::to_string(p99));
  for (auto& c : voters) {
    c->close();
  }
  observer->close();
}

}  // namespace
}  // namespace rapteam::web::testing

// A proxy's MQTT link in a process of its own, for the tests that kill a proxy (SIGKILL: no
// DISCONNECT, so the broker publishes its will) and start it again.
//
//   mqtt_test_peer PORT PROXY PASSWORD
//
// Prints "connected" once its link is Connected, "frame FROM SEQ" for every frame it receives, and
// "peer NAME failed|back" for every peer status; runs until it is killed.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include <rapteam/net/mqtt_link.hpp>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: mqtt_test_peer PORT PROXY PASSWORD\n");
    return 2;
  }
  const std::string proxy = argv[2];
  rapteam::net::MqttConfig config;
  config.port = static_cast<std::uint16_t>(std::atoi(argv[1]));
  config.credentials[proxy] = {proxy, argv[3]};

  boost::asio::io_context io;
  rapteam::NullLogSink log;
  rapteam::net::MqttLink link(io, config, log);
  link.on_connection([](const rapteam::RapId&, const rapteam::net::MqttConnection& connection) {
    std::printf("%s\n", to_string(connection.state));
    std::fflush(stdout);
  });
  link.open(
      proxy,
      [](rapteam::wire::Frame frame) {
        std::printf("frame %s %llu\n", frame.from.c_str(),
                    static_cast<unsigned long long>(frame.seq));
        std::fflush(stdout);
      },
      [](const rapteam::RapId& peer, rapteam::PeerStatus status) {
        std::printf("peer %s %s\n", peer.c_str(),
                    status == rapteam::PeerStatus::Failed ? "failed" : "back");
        std::fflush(stdout);
      });
  auto work = boost::asio::make_work_guard(io);
  io.run();
}

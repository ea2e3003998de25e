// The network `rapteam proxy` runs its proxies over, built from the roster and the options: the
// in-process transport (memory), or a network link (net::TcpLink, net::MqttLink) under one
// net::ReliableTransport per process; with --fault-*, a net::FaultInjectingLink between the link
// and the reliable transport (for tests: 20 % dropped, 10 % duplicated must not change a team's
// outcome). proxy_command.cpp runs the proxies; this file only builds and describes what they
// talk through. docs/deployment.md says what each transport needs.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <nlohmann/json.hpp>

#include <rapteam/comm/in_process_transport.hpp>
#include <rapteam/core/diagnostic.hpp>
#include <rapteam/net/fault_injecting_link.hpp>
#include <rapteam/net/memory_link.hpp>
#include <rapteam/net/mqtt_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
#include <rapteam/net/tcp_link.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::cli {

/// What of `rapteam proxy`'s options the network needs.
struct NetworkOptions {
  std::string roster;                ///< the roster file, for locating errors
  std::vector<std::string> proxies;  ///< the RAPs run in this process (all in the roster)
  std::string transport = "memory";  ///< memory, tcp or mqtt
  std::string keys;                  ///< tcp: the folder `rapteam keys` wrote
  bool plain_tcp = false;            ///< tcp: --plain-tcp-for-loopback-benchmarks
  double failure_time = to_seconds(net::ReliableParams{}.failure_time);
  /// --fault-drop, --fault-duplicate, --fault-seed. Any probability above 0 puts a
  /// FaultInjectingLink under the reliable transport; over memory the proxies then talk through
  /// a net::MemoryLink under the reliable transport, which has something to repair, instead of
  /// the in-process transport.
  net::Faults faults;
  /// The reliable transport's incarnation; 0: the system clock's microseconds (a new run).
  std::uint64_t incarnation = 0;

  bool injects_faults() const { return faults.drop > 0.0 || faults.duplicate > 0.0; }
};

/// The transport the proxies of this process share and what it is built on. Members are
/// destroyed in reverse order: the reliable transport before the links it sends through.
struct Network {
  std::string kind;
  std::unique_ptr<comm::InProcessTransport> memory;
  std::unique_ptr<net::MemoryLink> memory_link;  // memory with faults
  std::unique_ptr<net::TcpLink> tcp;
  std::unique_ptr<net::MqttLink> mqtt;
  std::unique_ptr<net::FaultInjectingLink> faulty;  // with --fault-*
  std::unique_ptr<net::ReliableTransport> reliable;

  Transport& transport() {
    if (reliable) {
      return *reliable;
    }
    return *memory;
  }
};

/// Why the network could not be set up from the roster and the files: printed, exit 1.
struct NetworkError {
  std::vector<Diagnostic> errors;
};

/// Options that do not fit together (or with the transport): printed as bad usage, exit 2.
struct NetworkUsageError {
  std::string message;
};

/// Builds the network of `o.transport` from `roster` on `io` and `executor`. Throws NetworkError
/// for what the roster or the files lack, NetworkUsageError for options that do not fit, and
/// std::exception for a link that cannot be built (TLS files that do not load).
Network make_network(const NetworkOptions& o, const top::Roster& roster,
                     boost::asio::io_context& io, Executor& executor, LogSink& log);

/// The teammates of `id`: every other RAP that shares a team with it, in roster order.
std::vector<RapId> teammates_of(const top::Roster& roster, const RapId& id);

/// What the network did, for the status line: `kind`, and over a network the reliable
/// protocol's counters, the link's, and with --fault-* the faults injected (`faults_dropped`,
/// `faults_duplicated`).
nlohmann::json network_status(const Network& n, const std::vector<RapId>& proxies);

}  // namespace rapteam::cli

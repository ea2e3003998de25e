// `rapteam bench allocate --transport tcp|mqtt`: the allocation workload of `rapteam bench
// allocate` (rapteam/testing/allocation_workload.hpp) with every proxy in this process on the real
// clock (net::AsioExecutor), talking over real loopback sockets: net::ReliableTransport over a
// plain TcpLink, or over an MqttLink through a Mosquitto broker this run starts on a free port.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include <rapteam/testing/allocation_workload.hpp>

namespace rapteam::cli {

enum class BenchTransport { Memory, Tcp, Mqtt };

/// What a run over a network did, beside AllocationResult's figures.
struct NetworkAllocationResult {
  /// The timed round: `seconds` from the first fire to the last message delivered.
  testing::AllocationResult allocation;
  std::uint64_t frames = 0;  ///< every frame the timed round sent (data, acks, hellos, ...)
  std::uint64_t retransmissions = 0;  ///< of those
  /// Over TCP: connections open when the timed round began (one per pair of proxies), and
  /// those it opened itself (none, unless one broke).
  std::size_t connections_open = 0;
  std::size_t connections_opened = 0;
  /// The cold round before it: the same workload on the team just started, its connections
  /// opened on demand by its first messages (its fires then put out, ending their plans).
  double cold_seconds = 0;
  std::uint64_t cold_messages = 0;
  /// CPU time (user and system, every thread of this process) the timed round took, from its
  /// first fire to its last message (to within a millisecond; not the quiet wait after it); the
  /// broker's, over MQTT, is its own process's and not counted.
  double cpu_seconds = 0;
  /// Over MQTT: the messages the link published in the timed round (a batch of frames counts
  /// once: what the broker routed), and the broker's CPU time over the round (its process's
  /// /proc/PID/schedstat); -1 where unknown.
  std::uint64_t mqtt_messages = 0;
  double broker_cpu_seconds = -1;
  double setup_seconds = 0;  ///< building the team (and, over MQTT, connecting it), not timed
  std::size_t threads = 1;   ///< groups of proxies, each on a thread of its own
  bool settled = false;      ///< false: the time limit came first
};

/// Runs the workload over `transport` (Tcp or Mqtt) twice on one team: a cold round (the team just
/// started; its fires are then put out) and the timed round (the same fires again, on the team
/// whose connections are open, as a running team's are). Set-up is not timed: over TCP it has
/// each proxy watch its teammates (as rapteam proxy does), which opens a connection per pair and
/// starts the heartbeats; over MQTT it connects every client to the broker; a
/// round's clock runs from the first fire sensed until the last message of the allocation was
/// delivered: every role held, every message sent delivered, and nothing more sent for `quiet`
/// after. Stops at `limit` (wall clock, the whole run) if that never happens. Throws
/// std::runtime_error when the broker or a socket cannot be had, and, over TCP, before anything
/// runs when the process may not open a descriptor for each end of every pair's connection
/// (`ulimit -Hn`; the message says how many the team needs).
///
/// The team is dealt out, in roster order, over `threads` groups (0: one per core, as
/// std::thread::hardware_concurrency says, less the one the broker keeps busy over MQTT; never
/// more than the proxies), each with its own
/// io_context on a thread of its own, its own clock, link and reliable transport, as proxies in
/// separate processes would be: proxies of two groups talk over the same loopback sockets as
/// two of one group. One group is one thread, as every run was until 2026-12-18.
NetworkAllocationResult run_allocation_over_network(
    const testing::AllocationWorkload& workload, BenchTransport transport, std::size_t threads = 0,
    std::chrono::milliseconds quiet = std::chrono::milliseconds(50),
    std::chrono::seconds limit = std::chrono::seconds(120));

/// Raises this process's soft limit of open file descriptors to `needed` if it is lower; false
/// when it cannot (the hard limit is lower).
bool ensure_descriptors(std::size_t needed);

/// This process's peak resident set (VmHWM of /proc/self/status) in bytes; 0 if unknown.
std::size_t peak_rss_bytes();

/// The CPU time (user and system) this process has used so far, in seconds.
double process_cpu_seconds();

/// The CPU time process `pid` has used so far, in seconds (the first field of
/// /proc/PID/schedstat, in nanoseconds); -1 if it cannot be read.
double process_cpu_seconds(int pid);

}  // namespace rapteam::cli

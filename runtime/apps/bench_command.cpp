// `rapteam bench allocate`: the role-allocation workload on the in-process transport, or over
// real loopback sockets (--transport tcp, mqtt), one JSON object on stdout, progress on stderr.
// Several transports (--transport memory,tcp,mqtt) each run in a child process of their own, so
// that each peak RSS is that run's alone, and the object compares their wall times.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <rapteam/testing/allocation_workload.hpp>

#include "commands.hpp"
#include "network_allocation.hpp"

namespace rapteam::cli {

namespace {

BenchTransport transport_named(const std::string& name) {
  if (name == "tcp") {
    return BenchTransport::Tcp;
  }
  if (name == "mqtt") {
    return BenchTransport::Mqtt;
  }
  return BenchTransport::Memory;
}

/// One run, as a JSON object: AllocationResult's fields, and the transport, messages per role,
/// peak RSS; over a network also frames (per role), retransmissions and the untimed set-up.
nlohmann::json run_one(const testing::AllocationWorkload& workload, const std::string& name,
                       std::size_t threads, const std::function<void(std::size_t)>& progress) {
  nlohmann::json out;
  if (transport_named(name) == BenchTransport::Memory) {
    // Building the team of a hundred proxies is counted too: it takes a few milliseconds.
    const double cpu_started = process_cpu_seconds();
    out = nlohmann::json::parse(testing::run_allocation_workload(workload, progress).json());
    out["cpu_seconds"] = process_cpu_seconds() - cpu_started;
  } else {
    const NetworkAllocationResult r =
        run_allocation_over_network(workload, transport_named(name), threads);
    out = nlohmann::json::parse(r.allocation.json());
    out["threads"] = r.threads;
    out["frames"] = r.frames;
    out["frames_per_role"] =
        workload.roles > 0 ? static_cast<double>(r.frames) / static_cast<double>(workload.roles)
                           : 0.0;
    out["retransmissions"] = r.retransmissions;
    if (transport_named(name) == BenchTransport::Tcp) {
      out["connections_open"] = r.connections_open;
      out["connections_opened"] = r.connections_opened;
    }
    out["cold_seconds"] = r.cold_seconds;
    out["cold_messages"] = r.cold_messages;
    out["setup_seconds"] = r.setup_seconds;
    out["cpu_seconds"] = r.cpu_seconds;
    out["settled"] = r.settled;
    if (transport_named(name) == BenchTransport::Mqtt) {
      out["mqtt_messages"] = r.mqtt_messages;
      out["broker_cpu_seconds"] = r.broker_cpu_seconds;
    }
    out.erase("simulated_seconds");  // the real clock: the same as seconds
  }
  out["transport"] = name;
  out["messages_per_role"] =
      workload.roles > 0 ? out["messages"].get<double>() / static_cast<double>(workload.roles)
                         : 0.0;
  out["peak_rss_bytes"] = peak_rss_bytes();
  return out;
}

bool succeeded(const nlohmann::json& run) {
  return run.value("allocated", std::size_t{0}) == run.value("roles", std::size_t{1}) &&
         run.value("duplicates", std::size_t{1}) == 0;
}

/// run_one in a child process: its JSON through a pipe (or an "error" if it failed).
nlohmann::json run_in_child(const testing::AllocationWorkload& workload, const std::string& name,
                            std::size_t threads) {
  int fds[2];
  if (pipe(fds) != 0) {
    return {{"transport", name}, {"error", "pipe() failed"}};
  }
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0) {
    return {{"transport", name}, {"error", "fork() failed"}};
  }
  if (child == 0) {
    close(fds[0]);
    std::string text;
    try {
      text = run_one(workload, name, threads, {}).dump();
    } catch (const std::exception& e) {
      text = nlohmann::json{{"transport", name}, {"error", e.what()}}.dump();
    }
    const char* data = text.data();
    std::size_t left = text.size();
    while (left > 0) {
      const ssize_t n = write(fds[1], data, left);
      if (n <= 0) {
        break;
      }
      data += n;
      left -= static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) {
    text.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  auto parsed = nlohmann::json::parse(text, nullptr, false);
  if (parsed.is_discarded() || !parsed.is_object()) {
    return {{"transport", name}, {"error", "the run's process ended without a result"}};
  }
  return parsed;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* bench =
      app.add_subcommand("bench", "Run a built-in workload and print its figures as JSON");
  bench->require_subcommand(1);
  auto* allocate = bench->add_subcommand(
      "allocate",
      "Allocate R FightFire roles among N proxies of capacity C on the in-process transport");
  auto workload = std::make_shared<testing::AllocationWorkload>();
  auto max_asked = std::make_shared<std::string>("infinite");
  auto quiet = std::make_shared<bool>(false);
  auto threads = std::make_shared<std::size_t>(0);
  auto transports = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"memory"});
  allocate->add_option("--proxies", workload->proxies, "N: proxies able to fight fires")
      ->check(CLI::Range(std::size_t{1}, testing::kMaxWorkloadProxies))
      ->capture_default_str();
  allocate->add_option("--roles", workload->roles, "R: Fire beliefs, one role each")
      ->check(CLI::Range(std::size_t{0}, testing::kMaxWorkloadRoles))
      ->capture_default_str();
  allocate->add_option("--capacity", workload->capacity, "C: roles a proxy holds at most")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1'000'000}))
      ->capture_default_str();
  allocate->add_flag("--observer", workload->observer,
                     "one more proxy, unable to fight fires, senses every fire");
  allocate->add_option("--max-asked", *max_asked, "maxAsked: a count, a percentage, or infinite")
      ->capture_default_str();
  allocate->add_option("--seed", workload->seed, "the network's seed")
      ->check(command::seed_check())
      ->capture_default_str();
  allocate->add_flag("--quiet", *quiet, "no progress line on stderr");
  allocate
      ->add_option("--transport", *transports,
                   "memory (in-process, simulated clock), tcp (plain TCP on loopback) or mqtt "
                   "(a Mosquitto broker on loopback), every proxy in this process; several, "
                   "comma-separated, run one after the other and are compared")
      ->delimiter(',')
      ->check(CLI::IsMember({"memory", "tcp", "mqtt"}))
      ->capture_default_str();
  allocate
      ->add_option("--threads", *threads,
                   "over tcp and mqtt: groups of proxies, each on a thread of its own with its own "
                   "io_context and link, as separate processes would be (0: one per core, less "
                   "the broker's over mqtt); the "
                   "in-process transport runs on one thread, its simulated clock")
      ->check(CLI::Range(std::size_t{0}, std::size_t{256}))
      ->capture_default_str();
  allocate->callback([workload, max_asked, quiet, transports, threads] {
    // The range `rapteam run` allows: a share of the team above 100 % means nothing.
    auto parsed = top::MaxAsked::parse(*max_asked);
    if (!parsed) {
      std::fprintf(stderr,
                   "rapteam bench allocate: --max-asked must be a count (3), a percentage from "
                   "0%% to 100%% (50%%) or infinite; found '%s'\n",
                   max_asked->c_str());
      throw CLI::RuntimeError(command::kExitUsage);
    }
    workload->max_asked = *parsed;
    if (transports->size() > 1) {
      // Each in a process of its own, so that each peak RSS is that run's.
      nlohmann::json runs = nlohmann::json::array();
      bool ok = true;
      for (const auto& name : *transports) {
        if (!*quiet) {
          std::fprintf(stderr, "allocating over %s...\n", name.c_str());
        }
        runs.push_back(run_in_child(*workload, name, *threads));
        ok = ok && succeeded(runs.back());
      }
      nlohmann::json out{{"runs", runs}};
      for (const auto& run : runs) {
        if (run.value("transport", "") == "memory" && run.contains("seconds")) {
          nlohmann::json ratio = nlohmann::json::object();
          for (const auto& other : runs) {
            if (other.contains("seconds") && run["seconds"].get<double>() > 0) {
              ratio[other.value("transport", "")] =
                  other["seconds"].get<double>() / run["seconds"].get<double>();
            }
          }
          out["wall_time_vs_memory"] = ratio;
          // On a shared machine the wall clock says as much about the other load: the CPU
          // time each run took is compared too.
          nlohmann::json cpu_ratio = nlohmann::json::object();
          for (const auto& other : runs) {
            if (other.contains("cpu_seconds") && run.value("cpu_seconds", 0.0) > 0) {
              cpu_ratio[other.value("transport", "")] =
                  other["cpu_seconds"].get<double>() / run["cpu_seconds"].get<double>();
            }
          }
          out["cpu_time_vs_memory"] = cpu_ratio;
        }
      }
      std::cout << out.dump() << '\n';
      if (!ok) {
        throw CLI::RuntimeError(command::kExitFailed);
      }
      return;
    }
    const auto total = workload->roles;
    auto progress = [&](std::size_t allocated) {
      if (!*quiet) {
        std::fprintf(stderr, "\rallocating: %zu of %zu roles", allocated, total);
      }
    };
    nlohmann::json result;
    try {
      result = run_one(*workload, transports->front(), *threads, progress);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rapteam bench allocate: %s\n", e.what());
      throw CLI::RuntimeError(command::kExitFailed);
    }
    if (!*quiet) {
      std::fprintf(stderr, "\n");
    }
    std::cout << result.dump() << '\n';
    if (!succeeded(result)) {
      throw CLI::RuntimeError(command::kExitFailed);
    }
  });
}

}  // namespace rapteam::cli

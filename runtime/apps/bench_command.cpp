// `rapteam bench allocate`: the role-allocation workload on the in-process transport, one JSON
// object on stdout, progress on stderr.
#include <cstdio>
#include <iostream>
#include <string>

#include <rapteam/testing/allocation_workload.hpp>

#include "commands.hpp"

namespace rapteam::cli {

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
  allocate->callback([workload, max_asked, quiet] {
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
    const auto total = workload->roles;
    auto progress = [&](std::size_t allocated) {
      if (!*quiet) {
        std::fprintf(stderr, "\rallocating: %zu of %zu roles", allocated, total);
      }
    };
    const auto result = testing::run_allocation_workload(*workload, progress);
    if (!*quiet) {
      std::fprintf(stderr, "\n");
    }
    std::cout << result.json() << '\n';
    if (result.allocated != result.roles || result.duplicates != 0) {
      throw CLI::RuntimeError(command::kExitFailed);
    }
  });
}

}  // namespace rapteam::cli

// Runs the warehouse team in-process: every proxy on one simulated clock and the in-process
// transport, each RAP with the adapter its roster entry names, made through the registry.
//
//   run_team [DIR]   (DIR holds roster.xml and plans.xml; default: this example's folder)
#include <cstdio>
#include <filesystem>
#include <memory>

#include <rapteam/proxy/adapter_registry.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/top/loader.hpp>

#include "warehouse_robot.hpp"

namespace {

template <typename T>
std::shared_ptr<const T> load_or_exit(rapteam::Loaded<T> loaded) {
  if (!loaded.ok()) {
    for (const auto& error : loaded.errors) {
      std::fprintf(stderr, "%s\n", error.str().c_str());  // FILE:LINE:COL: error: ...
    }
    std::exit(1);
  }
  return std::make_shared<const T>(std::move(*loaded.value));
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : EXAMPLE_DIR;
  auto plans = load_or_exit(rapteam::top::load_plans({dir / "plans.xml"}));
  auto roster = load_or_exit(rapteam::top::load_roster(dir / "roster.xml"));
  // What only the two together can show: a plan for an unknown team, a role nobody can fill.
  if (const auto errors = rapteam::top::check_plans_against_roster(*plans, *roster);
      !errors.empty()) {
    for (const auto& error : errors) {
      std::fprintf(stderr, "%s\n", error.str().c_str());
    }
    return 1;
  }

  rapteam::proxy::AdapterRegistry registry;
  warehouse::register_adapters(registry);
  // The roster's adapter names and parameters, against the manifests (what `rapteam validate`
  // does for the adapters the rapteam program registers).
  if (const auto errors = registry.check(*roster); !errors.empty()) {
    for (const auto& error : errors) {
      std::fprintf(stderr, "%s\n", error.str().c_str());
    }
    return 1;
  }
  rapteam::proxy::SimulatedTeam team(plans, roster, registry.factory(roster));
  team.start();
  team.sense("supervisor", rapteam::Belief("Order", "o1").set("order", "o1").set("shipped", false));
  team.run_for(std::chrono::minutes(2));

  const bool shipped = team.proxy("supervisor").active_plan_count() == 0;
  std::printf("%llu messages; order o1 shipped: %s\n",
              static_cast<unsigned long long>(team.transport().counters().total_sent()),
              shipped ? "yes" : "no");
  return shipped ? 0 : 1;
}

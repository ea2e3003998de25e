// 01_fight_fire: the smallest whole team. It teaches how the pieces fit: load seed 003's Figure 2
// plan and a roster from XML, give every RAP an adapter, put the proxies on a simulated network,
// let a brigade see fires, and watch the team instantiate plans, allocate roles (escalating to the
// fire chief when the brigades are all busy), put the fires out and end the plans everywhere.
//
//   build/release/examples/01_fight_fire [PLANS-DIR [ROSTER]]
//
// (defaults: plans/rescue for seed 003's fight-fire.xml, examples/01_fight_fire_roster.xml for
// three brigades and the chief)
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <rapteam/proxy/adapter_registry.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/top/loader.hpp>

using namespace rapteam;

namespace {

// Prints what the proxies log, with the simulated time.
class Narrator final : public LogSink {
 public:
  void watch(const Executor& clock) { clock_ = &clock; }
  void write(LogLevel level, std::string_view proxy, std::string_view text) override {
    if (level != LogLevel::Debug && clock_ != nullptr) {
      std::printf("%7.2fs  %-10.*s %.*s\n", to_seconds(clock_->now()),
                  static_cast<int>(proxy.size()), proxy.data(), static_cast<int>(text.size()),
                  text.data());
    }
  }

 private:
  const Executor* clock_ = nullptr;
};

// A fire brigade: it takes what its proxy gives it, drives there, and after a while reports the
// fire out. A real brigade would be a simulator or a truck; its proxy would not know the
// difference.
class Brigade final : public RapAdapter {
 public:
  void attach(RapContext& context) override { context_ = &context; }
  void offer(OfferId offer, const RoleInfo&) override { context_->answer(offer, true); }
  void assigned(const RoleInfo& role) override {
    std::printf("%7.2fs  %-10s drives to %s\n", to_seconds(context_->now()),
                context_->rap().c_str(), role.role.str().c_str());
    const Binding where = role.binding;
    context_->executor().schedule_after(std::chrono::seconds(60), [this, where] {
      const std::string location = std::get<std::string>(where.front().value);
      context_->observe(
          Belief("Fire", location).set("location", location).set("extinguished", true));
    });
  }
  void revoked(const RoleInfo& role, RevokeReason) override {
    std::printf("%7.2fs  %-10s is done with %s\n", to_seconds(context_->now()),
                context_->rap().c_str(), role.role.str().c_str());
  }

 private:
  RapContext* context_ = nullptr;
};

// The fire chief, played here by a program: he looks at what his proxy knows of the brigades and
// gives a role-allocation role to the most capable one that is free, or holds it.
class Chief final : public RapAdapter {
 public:
  void attach(RapContext& context) override { context_ = &context; }
  void offer(OfferId offer, const RoleInfo&) override { context_->answer(offer, true); }
  void assigned(const RoleInfo& role) override {
    if (role.kind != RoleKind::Allocation) {
      return;
    }
    for (const auto& brigade : context_->teammates(role.role)) {
      if (brigade.load < brigade.capacity && brigade.available) {
        std::printf("%7.2fs  %-10s sends %s to %s\n", to_seconds(context_->now()),
                    context_->rap().c_str(), brigade.id.c_str(), role.role.str().c_str());
        context_->assign(role.role, brigade.id);
        return;
      }
    }
    std::printf("%7.2fs  %-10s holds %s: nobody is free\n", to_seconds(context_->now()),
                context_->rap().c_str(), role.role.str().c_str());
  }
  void revoked(const RoleInfo&, RevokeReason) override {}

 private:
  RapContext* context_ = nullptr;
};

template <typename T>
std::shared_ptr<const T> load_or_exit(rapteam::Loaded<T> loaded) {
  if (!loaded.ok()) {
    for (const auto& error : loaded.errors) {
      std::fprintf(stderr, "%s\n", error.str().c_str());
    }
    std::exit(1);
  }
  return std::make_shared<const T>(std::move(*loaded.value));
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : RAPTEAM_PLANS_DIR;
  const std::filesystem::path roster_file = argc > 2 ? argv[2] : RAPTEAM_EXAMPLE_ROSTER;
  auto plans = load_or_exit(top::load_plans({dir / "fight-fire.xml"}));
  auto roster = load_or_exit(top::load_roster(roster_file));

  // Every RAP gets the adapter its roster entry names: each adapter registers under its name,
  // with the manifest of the roster parameters it reads (none here). A name nobody registered
  // is an error when the team is built.
  proxy::AdapterRegistry adapters;
  adapters.add({.name = "rescue.brigade", .doc = "this example's fire brigade", .parameters = {}},
               [](const top::RapSpec&, const std::shared_ptr<const top::Roster>&) {
                 return std::make_unique<Brigade>();
               });
  adapters.add({.name = "rescue.chief", .doc = "this example's fire chief", .parameters = {}},
               [](const top::RapSpec&, const std::shared_ptr<const top::Roster>&) {
                 return std::make_unique<Chief>();
               });
  Narrator narrator;
  proxy::SimulatedTeamOptions options;
  options.log = &narrator;
  proxy::SimulatedTeam team(plans, roster, adapters.factory(roster), options);
  narrator.watch(team.executor());
  team.start();

  // Two fires need four brigades (Primary and Secondary each); there are three, so one role
  // climbs to the fire chief, who holds it until a brigade comes free.
  for (const char* building : {"b3", "b7"}) {
    team.sense("brigade-1",
               Belief("Fire", building).set("location", building).set("extinguished", false));
  }
  team.run_for(std::chrono::minutes(5));

  const auto& counters = team.transport().counters();
  std::printf("\n%llu messages; every plan ended: %s\n",
              static_cast<unsigned long long>(counters.total_sent()),
              team.proxy("brigade-1").active_plan_count() == 0 ? "yes" : "no");
  return 0;
}

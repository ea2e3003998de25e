// A proxy's journal (issue 14, docs/journal.md): how many inputs one proxy handles per second
// with the journal off, on with synchronous=NORMAL, and on with FULL, in the same run; and how
// long a proxy holding 1,000 roles takes to recover from its journal.
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <rapteam/journal/journal.hpp>
#include <rapteam/testing/team_harness.hpp>

namespace {

using namespace rapteam;

// One brigade, alone in its team (no messages: the proxy's own cost), able to hold many roles.
std::string roster(int capacity) {
  return fmt::format(R"(<Roster>
  <Team Name="T"/>
  <Rap Id="brigade-1" Kind="agent" Capacity="{}">
    <Member Team="T"/><Capability Name="FightFire" Value="0.9"/>
  </Rap>
</Roster>)",
                     capacity);
}

constexpr const char* kPlans = R"(
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="T"/></Team>
  <Precondition><Key Name="location" Type="Input"/><Key Name="extinguished" Value="False"/></Precondition>
  <Postcondition Type="achieved"><Key Name="extinguished" Type="True"/></Postcondition>
  <Role Name="FightFire" Label="Primary"/>
</TeamPlanTemplate>)";

Belief fire(const std::string& at, bool out) {
  return Belief("Fire", at).set("location", at).set("extinguished", out);
}

std::filesystem::path scratch(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             fmt::format("rapteam-journal-bench-{}-{}", name, ::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

testing::HarnessOptions with_journal(const std::filesystem::path& dir, int mode) {
  testing::HarnessOptions options;
  if (mode > 0) {
    options.team.journals = [dir, mode](const top::RapSpec& spec) {
      return std::make_unique<journal::SqliteJournal>(
          (dir / (spec.id + ".journal")).string(), journal::Identity{spec.id, "bench", "bench"},
          journal::Options{mode == 2 ? journal::Sync::Full : journal::Sync::Normal});
    };
  }
  return options;
}

// Arg 0: no journal; 1: synchronous=NORMAL; 2: FULL. Each input starts or ends a plan (a fire
// seen burning, then out), and settles with the role taken or released.
void BM_ProxyInputs(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  const auto dir = scratch(fmt::format("inputs-{}", mode));
  {
    auto team = testing::TeamHarness::from_text(roster(1), kPlans, with_journal(dir, mode));
    team.team().start();
    std::uint64_t i = 0;
    for (auto _ : state) {
      team.sense("brigade-1", fire(fmt::format("b{}", i / 2 % 64), i % 2 == 1));
      team.team().executor().run_until_idle();
      ++i;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(i));
  }
  state.SetLabel(mode == 0 ? "journal off" : mode == 1 ? "journal, NORMAL" : "journal, FULL");
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_ProxyInputs)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

// A proxy whose RAP holds 1,000 roles (1,000 fires, one plan each) is started again on its
// journal: the time of start(), which replays every input.
void BM_RecoverAProxyHolding1000Roles(benchmark::State& state) {
  const auto dir = scratch("recover");
  {
    auto team = testing::TeamHarness::from_text(roster(1000), kPlans, with_journal(dir, 1));
    team.team().start();
    for (int i = 0; i < 1000; ++i) {
      team.sense("brigade-1", fire(fmt::format("b{}", i), false));
    }
    team.team().executor().run_until_idle();
  }
  std::size_t roles = 0;
  std::size_t inputs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto team = testing::TeamHarness::from_text(roster(1000), kPlans, with_journal(dir, 1));
    state.ResumeTiming();
    team.team().start();
    state.PauseTiming();
    roles = team.proxy("brigade-1").roles_held().size();
    inputs = team.proxy("brigade-1").recovered_events();
    state.ResumeTiming();
  }
  state.counters["roles_held"] = static_cast<double>(roles);
  state.counters["inputs_replayed"] = static_cast<double>(inputs);
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_RecoverAProxyHolding1000Roles)->Unit(benchmark::kMillisecond);

}  // namespace

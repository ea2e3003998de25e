// A proxy's journal (issue 14, docs/journal.md): how many inputs one proxy handles per second
// with the journal off, on with synchronous=NORMAL, and on with FULL, in the same run; and how
// long a proxy holding 1,000 roles takes to recover from its journal.
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <rapteam/comm/simulated_executor.hpp>
#include <rapteam/journal/journal.hpp>
#include <rapteam/net/memory_link.hpp>
#include <rapteam/net/reliable_transport.hpp>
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

class NullLog final : public LogSink {
 public:
  void write(LogLevel, std::string_view, std::string_view) override {}
};

// A message from "a" to "b" over ReliableTransport (a MemoryLink on the simulated clock), applied
// by b as an input, and acknowledged. Arg 0: no journal; 1: both ends journaled (NORMAL), with
// their transports' delivery state (the sender's numbered message before it leaves, the
// receiver's delivery in its input's transaction), as `rapteam proxy --journal` runs.
void BM_MessageOverTheReliableTransport(benchmark::State& state) {
  const bool journaled = state.range(0) == 1;
  const auto dir = scratch(fmt::format("delivery-{}", state.range(0)));
  {
    comm::SimulatedExecutor executor;
    NullLog log;
    net::MemoryLink link(executor, log);
    net::ReliableParams params;
    params.detect_failures = false;
    std::unique_ptr<journal::SqliteJournal> ja, jb;
    if (journaled) {
      ja = std::make_unique<journal::SqliteJournal>((dir / "a.journal").string(),
                                                    journal::Identity{"a", "bench", "bench"});
      jb = std::make_unique<journal::SqliteJournal>((dir / "b.journal").string(),
                                                    journal::Identity{"b", "bench", "bench"});
    }
    net::ReliableTransport a(executor, link, log, params);
    net::ReliableTransport b(executor, link, log, params);
    if (journaled) {
      a.keep_delivery_state("a", *ja);
      b.keep_delivery_state("b", *jb);
    }
    std::uint64_t applied = 0;
    a.attach("a", [](Message) {});
    b.attach("b", [&](Message m) {
      if (jb) {
        proxy::Event e;
        e.kind = proxy::Event::Kind::Message;
        e.message = std::move(m);
        jb->commit(e, {});
      }
      ++applied;
    });
    std::uint64_t i = 0;
    for (auto _ : state) {
      a.send(Message{"a", "b", msg::RoleProgress{"P", "r", "a", static_cast<double>(i), false}});
      executor.run_until_idle();
      ++i;
    }
    if (applied != i) {
      state.SkipWithError("a message was not applied once");
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(i));
  }
  state.SetLabel(journaled ? "journal, NORMAL, delivery state" : "journal off");
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_MessageOverTheReliableTransport)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

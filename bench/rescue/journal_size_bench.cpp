// The journals of the default rescue run (`rapteam run` without arguments, issue 14): one SQLite
// file per proxy; their total size and inputs after the whole run, and the run's time with them.
#include <filesystem>

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <rapteam/journal/journal.hpp>
#include <rapteam/rescue_team/team_run.hpp>

namespace {

using rapteam::rescue_team::ScenarioFile;
using rapteam::rescue_team::TeamRun;
using rapteam::rescue_team::TeamRunOptions;

void BM_DefaultRescueRunJournals(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("rapteam-rescue-journals-{}", ::getpid());
  double bytes = 0;
  double inputs = 0;
  double files = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    {
      TeamRunOptions options;
      options.journals = [&dir](const rapteam::top::RapSpec& spec) {
        return std::make_unique<rapteam::journal::SqliteJournal>(
            (dir / (spec.id + ".journal")).string(),
            rapteam::journal::Identity{spec.id, "rescue", "the default rescue run"});
      };
      TeamRun run(ScenarioFile{rapteam::rescue::default_scenario(), {}}, options);
      run.run_to_end();
    }
    state.PauseTiming();
    bytes = inputs = files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      bytes += static_cast<double>(entry.file_size());
      if (entry.path().extension() == ".journal") {
        files += 1;
        inputs += static_cast<double>(rapteam::journal::inspect(entry.path().string()).events);
      }
    }
    state.ResumeTiming();
  }
  state.counters["journal_bytes"] = bytes;
  state.counters["journal_files"] = files;
  state.counters["inputs"] = inputs;
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_DefaultRescueRunJournals)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

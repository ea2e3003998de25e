// The SQLite store of rescue runs and experiments: for each run the scenario, plans and roster it
// used (as text, so the record explains itself and can be replayed), its parameters and summary,
// the city after every step, every unit's state at every step, every building's fire state
// changes, and every role's history. One schema, versioned (PRAGMA user_version), created by this
// class; WAL journal; each run written in one transaction with statements prepared once.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/core/store_error.hpp>
#include <rapteam/rescue_team/run_record.hpp>
#include <rapteam/rescue_team/team_run.hpp>

namespace rapteam::rescue_team {

/// The database could not be opened, is not a rescue store, has a newer schema, or failed a
/// statement: the one store error of rapteam, named here because this library's interface throws
/// it.
using StoreError = rapteam::StoreError;

struct StoredRun {
  std::int64_t id = 0;
  std::optional<std::int64_t> experiment;
  std::string label;       ///< e.g. "10 brigades, maxAsked 0%, seed 3, chief A"
  std::string created;     ///< as the caller stamped it (the library reads no clock)
  bool replayable = true;  ///< false when a person played the chief
  RunSummary summary;
  std::string scenario_xml;
  std::string plans_xml;
  std::string roster_xml;
};

struct StoredExperiment {
  std::int64_t id = 0;
  std::string created;
  std::string parameters_json;
  std::string results_json;  ///< empty until finished
};

struct RunStoreOptions {
  /// Read only (`rapteam report`): the file must exist; nothing is created or written, not even
  /// the journal mode; an empty file is an empty store; a folder we may not write to is fine.
  bool read_only = false;
  /// How long a write waits for another program that holds the store (SQLite's busy handler,
  /// then the whole transaction tried again with back-off, 10 ms doubling up to 1 s), before it
  /// throws StoreError. `rapteam run --db-wait`.
  std::chrono::milliseconds lock_wait{60'000};
};

class RunStore {
 public:
  static constexpr int kSchemaVersion = 1;

  /// Opens the store at `file`: for writing (creating it and its schema if needed, in one
  /// transaction that is safe when several processes open a new file at once), or read-only.
  /// Before anything is written, a file with other tables and no schema version (another
  /// program's database) or a newer version is refused. Throws StoreError.
  explicit RunStore(const std::filesystem::path& file, RunStoreOptions options = {});
  ~RunStore();
  RunStore(const RunStore&) = delete;
  RunStore& operator=(const RunStore&) = delete;

  /// Saves a finished (or stopped) run; returns its id.
  std::int64_t save_run(const TeamRun& run, const std::string& label, const std::string& created,
                        std::optional<std::int64_t> experiment = std::nullopt);
  /// The same for a run recorded elsewhere (`rapteam run --processes`).
  std::int64_t save_run(const RunRecord& run, const std::string& label, const std::string& created,
                        std::optional<std::int64_t> experiment = std::nullopt);

  std::int64_t begin_experiment(const std::string& parameters_json, const std::string& created);
  void finish_experiment(std::int64_t id, const std::string& results_json);

  /// A file opened read-only that has no schema yet (it holds nothing).
  bool empty() const;

  /// Every run, oldest first (texts left empty: see run()).
  std::vector<StoredRun> runs() const;
  std::optional<StoredRun> run(std::int64_t id) const;
  std::vector<StoredExperiment> experiments() const;
  /// The score after every step of a run.
  std::vector<StepSample> steps(std::int64_t run) const;
  /// How many role events a run has.
  std::int64_t role_event_count(std::int64_t run) const;

 private:
  std::int64_t save_once(const RunRecord& run, const std::string& label, const std::string& created,
                         std::optional<std::int64_t> experiment);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rapteam::rescue_team

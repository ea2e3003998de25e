#include <fmt/format.h>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/rescue_team/run_store.hpp>
#include <rapteam/rescue_team/summary_json.hpp>

namespace rapteam::rescue_team {

namespace {

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS experiments(
  id INTEGER PRIMARY KEY,
  created TEXT NOT NULL,
  parameters_json TEXT NOT NULL,
  results_json TEXT NOT NULL DEFAULT '');
CREATE TABLE IF NOT EXISTS runs(
  id INTEGER PRIMARY KEY,
  experiment_id INTEGER REFERENCES experiments(id),
  label TEXT NOT NULL,
  created TEXT NOT NULL,
  scenario_name TEXT NOT NULL,
  seed INTEGER NOT NULL,
  steps INTEGER NOT NULL,
  brigades INTEGER NOT NULL,
  max_asked TEXT NOT NULL,
  chief TEXT NOT NULL,
  replayable INTEGER NOT NULL,
  scenario_xml TEXT NOT NULL,
  plans_xml TEXT NOT NULL,
  roster_xml TEXT NOT NULL,
  summary_json TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS steps(
  run_id INTEGER NOT NULL REFERENCES runs(id),
  step INTEGER NOT NULL,
  destroyed_share REAL NOT NULL,
  building_score REAL NOT NULL,
  health REAL NOT NULL,
  robocup_score REAL NOT NULL,
  civilians INTEGER NOT NULL,
  civilians_alive INTEGER NOT NULL,
  civilians_rescued INTEGER NOT NULL,
  buildings_on_fire INTEGER NOT NULL,
  messages INTEGER NOT NULL,
  chief_roles INTEGER NOT NULL,
  chief_performed INTEGER NOT NULL,
  PRIMARY KEY(run_id, step)) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS unit_states(
  run_id INTEGER NOT NULL REFERENCES runs(id),
  step INTEGER NOT NULL,
  unit TEXT NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  water INTEGER NOT NULL,
  activity TEXT NOT NULL,
  broken INTEGER NOT NULL);
CREATE INDEX IF NOT EXISTS unit_states_run ON unit_states(run_id, step);
CREATE TABLE IF NOT EXISTS fire_changes(
  run_id INTEGER NOT NULL REFERENCES runs(id),
  step INTEGER NOT NULL,
  building INTEGER NOT NULL,
  from_state TEXT NOT NULL,
  to_state TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS fire_changes_run ON fire_changes(run_id, step);
CREATE TABLE IF NOT EXISTS role_events(
  run_id INTEGER NOT NULL REFERENCES runs(id),
  step INTEGER NOT NULL,
  time_s REAL NOT NULL,
  role TEXT NOT NULL,
  rap TEXT NOT NULL,
  event TEXT NOT NULL,
  level INTEGER NOT NULL,
  detail TEXT NOT NULL);
CREATE INDEX IF NOT EXISTS role_events_run ON role_events(run_id, role);
)sql";

using sqlite::Database;
using sqlite::ResetOnExit;
using sqlite::Statement;
using sqlite::Transaction;

// Checks the schema of an opened file, or creates it in a new one (sqlite::open_schema: nothing
// is written to a file before it is known to be a rescue store); returns the version, 0 for an
// empty file opened for reading.
int check_schema(const Database& db) {
  const int version = sqlite::open_schema(
      db, {.kind = "rapteam rescue store", .version = RunStore::kSchemaVersion, .sql = kSchema});
  if (!db.read_only()) {
    db.exec("PRAGMA synchronous=NORMAL");
    db.exec("PRAGMA foreign_keys=ON");
  }
  return version;
}

sqlite::OpenOptions open_options(const RunStoreOptions& o) {
  return {.access = o.read_only ? sqlite::Access::ReadOnly : sqlite::Access::ReadWrite,
          .busy_timeout = o.lock_wait};
}

}  // namespace

// The prepared statements of a store that has the schema (an empty file read-only has none).
struct Statements {
  explicit Statements(const Database& d) : db(d) {}
  const Database& db;
  Statement insert_run{
      db,
      "INSERT INTO runs(experiment_id, label, created, scenario_name, seed, steps, brigades, "
      "max_asked, chief, replayable, scenario_xml, plans_xml, roster_xml, summary_json) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)"};
  Statement insert_step{
      db, "INSERT INTO steps VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)"};
  Statement insert_unit{db, "INSERT INTO unit_states VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)"};
  Statement insert_fire{db, "INSERT INTO fire_changes VALUES(?1, ?2, ?3, ?4, ?5)"};
  Statement insert_event{db, "INSERT INTO role_events VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)"};
  Statement insert_experiment{db,
                              "INSERT INTO experiments(created, parameters_json) VALUES(?1, ?2)"};
  Statement finish_experiment{db, "UPDATE experiments SET results_json=?2 WHERE id=?1"};
  Statement select_runs{
      db,
      "SELECT id, experiment_id, label, created, replayable, summary_json FROM runs ORDER BY id"};
  Statement select_run{db,
                       "SELECT id, experiment_id, label, created, replayable, summary_json, "
                       "scenario_xml, plans_xml, roster_xml FROM runs WHERE id=?1"};
  Statement select_steps{
      db,
      "SELECT step, destroyed_share, building_score, health, robocup_score, civilians, "
      "civilians_alive, civilians_rescued, buildings_on_fire, messages, chief_roles, "
      "chief_performed FROM steps WHERE run_id=?1 ORDER BY step"};
  Statement select_experiments{
      db, "SELECT id, created, parameters_json, results_json FROM experiments ORDER BY id"};
  Statement count_events{db, "SELECT count(*) FROM role_events WHERE run_id=?1"};
};

struct RunStore::Impl {
  Impl(const std::filesystem::path& file, const RunStoreOptions& o)
      : db(file.string(), open_options(o)), schema(check_schema(db)), options(o) {
    if (schema != 0) {
      statements.emplace(db);
    }
  }
  Statements& s() {
    if (!statements) {
      throw StoreError(fmt::format("{} was opened for reading", db.file()));
    }
    return *statements;
  }

  // Declaration order matters: the schema must exist before the statements are prepared, and the
  // statements are finalized before the connection closes.
  Database db;
  int schema;
  RunStoreOptions options;
  std::optional<Statements> statements;
};

RunStore::RunStore(const std::filesystem::path& file, RunStoreOptions options)
    : impl_(std::make_unique<Impl>(file, options)) {}

bool RunStore::empty() const {
  return impl_->schema == 0;
}

RunStore::~RunStore() = default;

std::int64_t RunStore::save_run(const TeamRun& run, const std::string& label,
                                const std::string& created,
                                std::optional<std::int64_t> experiment) {
  return save_run(record_of(run), label, created, experiment);
}

std::int64_t RunStore::save_run(const RunRecord& run, const std::string& label,
                                const std::string& created,
                                std::optional<std::int64_t> experiment) {
  // Another program may hold the store: the whole transaction is tried again, backing off, for
  // options.lock_wait in all (each try itself waits up to lock_wait for the lock).
  return sqlite::retry_while_busy(impl_->options.lock_wait,
                                  [&] { return save_once(run, label, created, experiment); });
}

std::int64_t RunStore::save_once(const RunRecord& run, const std::string& label,
                                 const std::string& created,
                                 std::optional<std::int64_t> experiment) {
  Statements& s = impl_->s();
  const RunSummary& summary = run.summary;
  Transaction tx(s.db);
  auto& r = s.insert_run;
  if (experiment) {
    r.bind(1, *experiment);
  } else {
    r.bind_null(1);
  }
  r.bind(2, label)
      .bind(3, created)
      .bind(4, summary.scenario)
      .bind(5, static_cast<std::int64_t>(summary.seed))
      .bind(6, std::int64_t{summary.steps})
      .bind(7, std::int64_t{summary.brigades})
      .bind(8, summary.max_asked)
      .bind(9, summary.chief)
      .bind(10, std::int64_t{run.replayable})
      .bind(11, run.scenario_xml)
      .bind(12, run.plans_xml)
      .bind(13, run.roster_xml)
      .bind(14, summary_to_json(summary));
  r.run();
  const std::int64_t id = s.db.last_insert_rowid();
  for (const auto& step : run.steps) {
    const auto& sc = step.score;
    s.insert_step.bind(1, id)
        .bind(2, std::int64_t{sc.step})
        .bind(3, sc.destroyed_share)
        .bind(4, sc.building_score)
        .bind(5, sc.health)
        .bind(6, sc.robocup_score)
        .bind(7, std::int64_t{sc.civilians})
        .bind(8, std::int64_t{sc.civilians_alive})
        .bind(9, std::int64_t{sc.civilians_rescued})
        .bind(10, std::int64_t{sc.buildings_on_fire})
        .bind(11, static_cast<std::int64_t>(step.messages))
        .bind(12, static_cast<std::int64_t>(step.chief_roles))
        .bind(13, static_cast<std::int64_t>(step.chief_performed))
        .run();
  }
  for (const auto& u : run.units) {
    s.insert_unit.bind(1, id)
        .bind(2, std::int64_t{u.step})
        .bind(3, run.unit_names.at(static_cast<std::size_t>(u.unit)))
        .bind(4, u.x)
        .bind(5, u.y)
        .bind(6, std::int64_t{u.water})
        .bind(7, rescue::to_string(u.activity))
        .bind(8, std::int64_t{u.broken})
        .run();
  }
  for (const auto& f : run.fires) {
    s.insert_fire.bind(1, id)
        .bind(2, std::int64_t{f.step})
        .bind(3, std::int64_t{f.building})
        .bind(4, rescue::to_string(f.from))
        .bind(5, rescue::to_string(f.to))
        .run();
  }
  for (const auto& e : run.role_events) {
    s.insert_event.bind(1, id)
        .bind(2, std::int64_t{e.step})
        .bind(3, e.time_s)
        .bind(4, e.role)
        .bind(5, e.rap)
        .bind(6, e.event)
        .bind(7, std::int64_t{e.level})
        .bind(8, e.detail)
        .run();
  }
  tx.commit();
  return id;
}

std::int64_t RunStore::begin_experiment(const std::string& parameters_json,
                                        const std::string& created) {
  return sqlite::retry_while_busy(impl_->options.lock_wait, [&] {
    impl_->s().insert_experiment.bind(1, created).bind(2, parameters_json).run();
    return impl_->db.last_insert_rowid();
  });
}

void RunStore::finish_experiment(std::int64_t id, const std::string& results_json) {
  sqlite::retry_while_busy(impl_->options.lock_wait, [&] {
    impl_->s().finish_experiment.bind(1, id).bind(2, results_json).run();
  });
}

namespace {

StoredRun read_run_head(const Statement& q) {
  StoredRun r;
  r.id = q.column_int(0);
  if (!q.column_null(1)) {
    r.experiment = q.column_int(1);
  }
  r.label = q.column_text(2);
  r.created = q.column_text(3);
  r.replayable = q.column_int(4) != 0;
  r.summary = summary_from_json(q.column_text(5)).value_or(RunSummary{});
  return r;
}

}  // namespace

std::vector<StoredRun> RunStore::runs() const {
  std::vector<StoredRun> out;
  if (!impl_->statements) {
    return {};
  }
  auto& q = impl_->statements->select_runs;
  const ResetOnExit reset(q);
  while (q.step()) {
    out.push_back(read_run_head(q));
  }
  return out;
}

std::optional<StoredRun> RunStore::run(std::int64_t id) const {
  if (!impl_->statements) {
    return {};
  }
  auto& q = impl_->statements->select_run;
  const ResetOnExit reset(q);
  q.bind(1, id);
  std::optional<StoredRun> out;
  while (q.step()) {
    StoredRun r = read_run_head(q);
    r.scenario_xml = q.column_text(6);
    r.plans_xml = q.column_text(7);
    r.roster_xml = q.column_text(8);
    out = std::move(r);
  }
  return out;
}

std::vector<StoredExperiment> RunStore::experiments() const {
  std::vector<StoredExperiment> out;
  if (!impl_->statements) {
    return {};
  }
  auto& q = impl_->statements->select_experiments;
  const ResetOnExit reset(q);
  while (q.step()) {
    out.push_back({q.column_int(0), q.column_text(1), q.column_text(2), q.column_text(3)});
  }
  return out;
}

std::vector<StepSample> RunStore::steps(std::int64_t run) const {
  std::vector<StepSample> out;
  if (!impl_->statements) {
    return {};
  }
  auto& q = impl_->statements->select_steps;
  const ResetOnExit reset(q);
  q.bind(1, run);
  while (q.step()) {
    StepSample s;
    s.score.step = static_cast<int>(q.column_int(0));
    s.score.destroyed_share = q.column_double(1);
    s.score.building_score = q.column_double(2);
    s.score.health = q.column_double(3);
    s.score.robocup_score = q.column_double(4);
    s.score.civilians = static_cast<int>(q.column_int(5));
    s.score.civilians_alive = static_cast<int>(q.column_int(6));
    s.score.civilians_rescued = static_cast<int>(q.column_int(7));
    s.score.buildings_on_fire = static_cast<int>(q.column_int(8));
    s.messages = static_cast<std::uint64_t>(q.column_int(9));
    s.chief_roles = static_cast<std::uint64_t>(q.column_int(10));
    s.chief_performed = static_cast<std::uint64_t>(q.column_int(11));
    out.push_back(s);
  }
  return out;
}

std::int64_t RunStore::role_event_count(std::int64_t run) const {
  if (!impl_->statements) {
    return {};
  }
  auto& q = impl_->statements->count_events;
  const ResetOnExit reset(q);
  q.bind(1, run);
  std::int64_t n = 0;
  while (q.step()) {
    n = q.column_int(0);
  }
  return n;
}

}  // namespace rapteam::rescue_team

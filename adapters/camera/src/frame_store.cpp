// The camera store on rapteam::sqlite: prepared statements kept for the store's life, explicit
// transactions for batches, WAL journal, schema versioned through PRAGMA user_version.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <rapteam/camera/frame_json.hpp>
#include <rapteam/camera/frame_store.hpp>
#include <rapteam/core/sqlite.hpp>

namespace rapteam::camera {
namespace {

// 'RAPC': marks the file as a rapteam camera store (PRAGMA application_id).
constexpr int kApplicationId = 0x52415043;

constexpr const char* kSchema = R"sql(
CREATE TABLE session (
  id        INTEGER PRIMARY KEY,
  label     TEXT NOT NULL,
  camera    TEXT NOT NULL,  -- JSON: w, h, zmin, zmax, kx, ky
  options   TEXT NOT NULL   -- JSON: eps, algorithm
);
CREATE TABLE request (
  session   INTEGER NOT NULL REFERENCES session(id),
  id        INTEGER NOT NULL,
  source    TEXT NOT NULL,  -- person | motion_sensor | team_belief
  arrival   INTEGER NOT NULL,
  departure INTEGER,        -- NULL while active
  z         REAL NOT NULL,
  polygon   TEXT NOT NULL,  -- JSON [[x, y], ...], counter-clockwise
  PRIMARY KEY (session, id)
);
CREATE TABLE frame (
  session         INTEGER NOT NULL REFERENCES session(id),
  period          INTEGER NOT NULL,
  x               REAL NOT NULL,
  y               REAL NOT NULL,
  z               REAL NOT NULL,
  satisfaction    REAL NOT NULL,
  evaluated       INTEGER NOT NULL,
  lattice_points  INTEGER NOT NULL,
  elapsed_us      INTEGER NOT NULL,
  active_requests INTEGER NOT NULL,
  PRIMARY KEY (session, period)
);
)sql";

using sqlite::Database;
using sqlite::ResetOnExit;
using sqlite::Statement;
using sqlite::Transaction;

int pragma_int(const Database& db, const char* sql) {
  Statement s(db, sql);
  const ResetOnExit reset(s);
  return s.step() ? static_cast<int>(s.column_int(0)) : 0;
}

RequestSource source_from(const std::string& text) {
  for (RequestSource s : {RequestSource::motion_sensor, RequestSource::team_belief}) {
    if (text == to_string(s)) {
      return s;
    }
  }
  return RequestSource::person;
}

// Checks the schema of an opened file, or creates it in a new one, before anything is written
// (sqlite::open_schema: several programs may open the same new store at once); returns the
// version. WAL: readers (a report, a viewer) do not block the camera director writing each
// period; an in-memory database has no WAL and keeps its "memory" journal.
int check_schema(const Database& db) {
  db.exec("PRAGMA foreign_keys = ON");
  const std::string sql = fmt::format("{}\nPRAGMA application_id = {};", kSchema, kApplicationId);
  const int version = sqlite::open_schema(
      db, {.kind = "rapteam camera store", .version = FrameStore::kSchemaVersion, .sql = sql});
  if (pragma_int(db, "PRAGMA application_id") != kApplicationId) {
    throw StoreError(fmt::format("{} is a SQLite file but not a rapteam camera store", db.file()));
  }
  db.exec("PRAGMA synchronous = NORMAL");
  return version;
}

}  // namespace

struct FrameStore::Impl {
  explicit Impl(const std::string& path) : db(path), schema(check_schema(db)) {}

  // Declaration order matters: the schema must exist before the statements are prepared, and the
  // statements are finalized before the connection closes.
  Database db;
  int schema;
  Statement insert_session{db, "INSERT INTO session (label, camera, options) VALUES (?, ?, ?)"};
  Statement select_session{db, "SELECT id, label, camera, options FROM session WHERE id = ?"};
  Statement insert_request{db,
                           "INSERT INTO request (session, id, source, arrival, departure, z, "
                           "polygon) VALUES (?, ?, ?, ?, ?, ?, ?)"};
  Statement update_departure{db, "UPDATE request SET departure = ? WHERE session = ? AND id = ?"};
  Statement select_requests{db,
                            "SELECT id, source, arrival, departure, z, polygon FROM request "
                            "WHERE session = ? ORDER BY id"};
  Statement insert_frame{db,
                         "INSERT INTO frame (session, period, x, y, z, satisfaction, evaluated, "
                         "lattice_points, elapsed_us, active_requests) "
                         "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"};
  Statement select_frames{db,
                          "SELECT period, x, y, z, satisfaction, evaluated, lattice_points, "
                          "elapsed_us, active_requests FROM frame WHERE session = ? ORDER BY "
                          "period"};
};

FrameStore::FrameStore(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}
FrameStore::~FrameStore() = default;
FrameStore::FrameStore(FrameStore&&) noexcept = default;
FrameStore& FrameStore::operator=(FrameStore&&) noexcept = default;

int FrameStore::schema_version() const {
  return pragma_int(impl_->db, "PRAGMA user_version");
}

std::int64_t FrameStore::begin_session(std::string_view label, const Camera& camera,
                                       const SearchOptions& options) {
  const nlohmann::ordered_json camera_json = {{"w", camera.w},       {"h", camera.h},
                                              {"zmin", camera.zmin}, {"zmax", camera.zmax},
                                              {"kx", camera.kx},     {"ky", camera.ky}};
  const nlohmann::ordered_json options_json = {
      {"eps", options.epsilon},
      {"algorithm", options.algorithm == Algorithm::exhaustive_lattice ? "lattice" : "bnb"}};
  Statement& s = impl_->insert_session;
  const ResetOnExit reset(s);
  s.bind(1, label)
      .bind(2, std::string_view(camera_json.dump()))
      .bind(3, std::string_view(options_json.dump()))
      .run();
  return impl_->db.last_insert_rowid();
}

std::optional<StoredSession> FrameStore::session(std::int64_t id) const {
  Statement& s = impl_->select_session;
  const ResetOnExit reset(s);
  s.bind(1, id);
  if (!s.step()) {
    return std::nullopt;
  }
  StoredSession out;
  out.id = s.column_int(0);
  out.label = s.column_text(1);
  const std::string camera_text = s.column_text(2), options_text = s.column_text(3);
  try {
    const auto camera = nlohmann::json::parse(camera_text);
    out.camera = Camera{camera.at("w").get<double>(),    camera.at("h").get<double>(),
                        camera.at("zmin").get<double>(), camera.at("zmax").get<double>(),
                        camera.at("kx").get<double>(),   camera.at("ky").get<double>()};
    const auto options = nlohmann::json::parse(options_text);
    out.epsilon = options.at("eps").get<double>();
    out.algorithm = options.at("algorithm").get<std::string>() == "lattice"
                        ? Algorithm::exhaustive_lattice
                        : Algorithm::branch_and_bound;
  } catch (const nlohmann::json::exception& e) {
    throw StoreError(
        fmt::format("session {} has an unreadable camera or options: {}", id, e.what()));
  }
  return out;
}

void FrameStore::add_requests(std::int64_t session, std::span<const TimedRequest> requests,
                              bool open_ended) {
  Transaction batch(impl_->db);
  Statement& s = impl_->insert_request;
  const ResetOnExit reset(s);
  for (const TimedRequest& r : requests) {
    s.bind(1, session)
        .bind(2, r.id)
        .bind(3, to_string(r.source))
        .bind(4, static_cast<std::uint64_t>(r.arrival));
    if (open_ended) {
      s.bind_null(5);
    } else {
      s.bind(5, static_cast<std::uint64_t>(r.departure));
    }
    s.bind(6, r.request.z).bind(7, std::string_view(polygon_to_json(r.request.region))).run();
  }
  batch.commit();
}

void FrameStore::set_departure(std::int64_t session, std::uint64_t id, std::uint64_t period) {
  Statement& s = impl_->update_departure;
  const ResetOnExit reset(s);
  s.bind(1, period).bind(2, session).bind(3, id).run();
  if (impl_->db.changes() == 0) {
    throw StoreError(fmt::format("session {} has no request {}", session, id));
  }
}

void FrameStore::add_frame(std::int64_t session, const PeriodFrame& f) {
  add_frames(session, std::span<const PeriodFrame>(&f, 1));
}

void FrameStore::add_frames(std::int64_t session, std::span<const PeriodFrame> frames) {
  Transaction batch(impl_->db);
  Statement& s = impl_->insert_frame;
  const ResetOnExit reset(s);
  for (const PeriodFrame& f : frames) {
    s.bind(1, session)
        .bind(2, f.period)
        .bind(3, f.frame.x)
        .bind(4, f.frame.y)
        .bind(5, f.frame.z)
        .bind(6, f.satisfaction)
        .bind(7, f.evaluated)
        .bind(8, f.lattice_points)
        .bind(9, f.elapsed_us)
        .bind(10, f.active_requests)
        .run();
  }
  batch.commit();
}

std::vector<StoredRequest> FrameStore::requests(std::int64_t session) const {
  std::vector<StoredRequest> out;
  Statement& s = impl_->select_requests;
  const ResetOnExit reset(s);
  s.bind(1, session);
  while (s.step()) {
    auto polygon = polygon_from_json(s.column_text(5));
    if (!polygon) {
      throw StoreError(fmt::format("session {} request {} has a bad polygon: {}", session,
                                   s.column_int(0), polygon.error()));
    }
    StoredRequest r{static_cast<std::uint64_t>(s.column_int(0)), source_from(s.column_text(1)),
                    static_cast<std::uint64_t>(s.column_int(2)), std::nullopt,
                    Request{std::move(polygon).value(), s.column_double(4)}};
    if (!s.column_null(3)) {
      r.departure = static_cast<std::uint64_t>(s.column_int(3));
    }
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<PeriodFrame> FrameStore::frames(std::int64_t session) const {
  std::vector<PeriodFrame> out;
  Statement& s = impl_->select_frames;
  const ResetOnExit reset(s);
  s.bind(1, session);
  while (s.step()) {
    out.push_back(PeriodFrame{
        static_cast<std::uint64_t>(s.column_int(0)),
        Frame{s.column_double(1), s.column_double(2), s.column_double(3)}, s.column_double(4),
        static_cast<std::uint64_t>(s.column_int(5)), static_cast<std::uint64_t>(s.column_int(6)),
        static_cast<std::uint64_t>(s.column_int(7)), static_cast<std::uint64_t>(s.column_int(8))});
  }
  return out;
}

}  // namespace rapteam::camera

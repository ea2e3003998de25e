#include <nlohmann/json.hpp>

#include <rapteam/core/sqlite.hpp>
#include <rapteam/sdv/json_format.hpp>
#include <rapteam/sdv/store.hpp>

namespace rapteam::sdv {

namespace {

using sqlite::Database;
using sqlite::ResetOnExit;
using sqlite::Statement;
using sqlite::Transaction;
using Json = nlohmann::ordered_json;

// Version 1 of the schema. Times are seconds on the caller's clock; image-relative times (t,
// arrived, entered_majority) are seconds since the image opened.
constexpr const char* kSchema = R"sql(
CREATE TABLE crowds (
  name TEXT PRIMARY KEY,
  images INTEGER NOT NULL DEFAULT 0            -- closed images so far: the k of the next image
);
CREATE TABLE images (
  id INTEGER PRIMARY KEY,
  crowd TEXT NOT NULL REFERENCES crowds(name),
  state TEXT NOT NULL CHECK (state IN ('open', 'closed', 'abandoned')),
  seq INTEGER,                                 -- k within the crowd, once closed
  opened_at REAL NOT NULL,
  planned_duration REAL NOT NULL,
  duration REAL,                               -- T_k, once closed
  options TEXT NOT NULL,                       -- JSON: grid, interest function, cut
  UNIQUE (crowd, seq)
);
CREATE TABLE votels (
  id INTEGER PRIMARY KEY,                      -- arrival order
  image INTEGER NOT NULL REFERENCES images(id),
  voter TEXT NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL, t REAL NOT NULL,
  cov_xx REAL, cov_xy REAL, cov_yy REAL        -- the voter's own covariance, if any
);
CREATE INDEX votels_by_image ON votels (image);
CREATE TABLE results (
  image INTEGER PRIMARY KEY REFERENCES images(id),
  threshold REAL NOT NULL,
  majority INTEGER,
  collaboration REAL NOT NULL,
  analysis TEXT NOT NULL                       -- JSON, the format `rapteam sdv` prints
);
CREATE TABLE outcomes (
  image INTEGER NOT NULL REFERENCES images(id),
  voter TEXT NOT NULL,
  x REAL NOT NULL, y REAL NOT NULL,
  arrived REAL NOT NULL, entered_majority REAL NOT NULL,
  region INTEGER NOT NULL, in_majority INTEGER NOT NULL, votels INTEGER NOT NULL,
  PRIMARY KEY (image, voter)
);
CREATE TABLE leadership (
  crowd TEXT NOT NULL REFERENCES crowds(name),
  voter TEXT NOT NULL,
  low_pass REAL NOT NULL,                      -- L as of image low_pass_image
  low_pass_image INTEGER NOT NULL,
  images_voted INTEGER NOT NULL,
  recent TEXT NOT NULL,                        -- JSON [[k, term], ...]: moving-average window
  PRIMARY KEY (crowd, voter)
);
)sql";

std::string options_json(const SessionOptions& o) {
  Json j;
  j["width"] = o.grid.width;
  j["height"] = o.grid.height;
  j["cols"] = o.grid.cols;
  j["rows"] = o.grid.rows;
  j["subcell"] = o.grid.subcell;
  j["covariance"] = {{o.covariance.xx, o.covariance.xy}, {o.covariance.xy, o.covariance.yy}};
  j["support_sigmas"] = o.kernel.support_sigmas;
  j["cut"] = o.consensus.cut == Cut::volume ? "volume" : "peak";
  j["measure"] = o.consensus.measure == VolumeMeasure::cap ? "cap" : "mass";
  j["ratio"] = o.consensus.ratio;
  j["tolerance"] = o.consensus.tolerance;
  j["connectivity"] = static_cast<int>(o.consensus.connectivity);
  return j.dump();
}

// Creates the schema in a new file, accepts the current version, refuses a newer one and another
// program's database, before anything is written (sqlite::open_schema: several programs may open
// the same new store at once).
int ensure_schema(const Database& db) {
  db.exec("PRAGMA foreign_keys = ON");
  static_cast<void>(sqlite::open_schema(
      db, {.kind = "rapteam SDV store", .version = SdvStore::kSchemaVersion, .sql = kSchema}));
  db.exec("PRAGMA synchronous = NORMAL");  // survives a process crash; fast in WAL mode
  return SdvStore::kSchemaVersion;
}

}  // namespace

struct SdvStore::Impl {
  explicit Impl(const std::filesystem::path& file) : db(file.string()), schema(ensure_schema(db)) {}

  // Declaration order matters: the schema must exist before the statements are prepared.
  Database db;
  int schema;
  Statement insert_crowd{db, "INSERT OR IGNORE INTO crowds (name) VALUES (?1)"};
  Statement insert_image{db,
                         "INSERT INTO images (crowd, state, opened_at, planned_duration, options) "
                         "VALUES (?1, 'open', ?2, ?3, ?4)"};
  Statement insert_votel{db,
                         "INSERT INTO votels (image, voter, x, y, t, cov_xx, cov_xy, cov_yy) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)"};
  Statement image_state{db, "SELECT state, crowd FROM images WHERE id = ?1"};
  Statement crowd_images{db, "SELECT images FROM crowds WHERE name = ?1"};
  Statement close_image{db,
                        "UPDATE images SET state = 'closed', seq = ?2, duration = ?3 "
                        "WHERE id = ?1 AND state = 'open'"};
  Statement insert_result{db,
                          "INSERT INTO results (image, threshold, majority, collaboration, "
                          "analysis) VALUES (?1, ?2, ?3, ?4, ?5)"};
  Statement insert_outcome{db,
                           "INSERT INTO outcomes (image, voter, x, y, arrived, entered_majority, "
                           "region, in_majority, votels) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, "
                           "?9)"};
  Statement upsert_leadership{
      db,
      "INSERT INTO leadership (crowd, voter, low_pass, low_pass_image, images_voted, recent) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6) ON CONFLICT (crowd, voter) DO UPDATE SET "
      "low_pass = excluded.low_pass, low_pass_image = excluded.low_pass_image, "
      "images_voted = excluded.images_voted, recent = excluded.recent"};
  Statement set_crowd_images{db, "UPDATE crowds SET images = ?2 WHERE name = ?1"};
  Statement abandon{db,
                    "UPDATE images SET state = 'abandoned' WHERE crowd = ?1 AND state = 'open'"};
  Statement select_leadership{
      db,
      "SELECT voter, low_pass, low_pass_image, images_voted, recent FROM leadership "
      "WHERE crowd = ?1"};
  Statement select_votels{db,
                          "SELECT voter, x, y, t, cov_xx, cov_xy, cov_yy FROM votels "
                          "WHERE image = ?1 ORDER BY id"};
  Statement select_result{db, "SELECT analysis FROM results WHERE image = ?1"};

  std::size_t images_of(std::string_view crowd) {
    const ResetOnExit guard(crowd_images);
    crowd_images.bind(1, crowd);
    return crowd_images.step() ? static_cast<std::size_t>(crowd_images.column_int(0)) : 0;
  }
};

SdvStore::SdvStore(const std::filesystem::path& file) : impl_(std::make_unique<Impl>(file)) {}
SdvStore::~SdvStore() = default;
SdvStore::SdvStore(SdvStore&&) noexcept = default;
SdvStore& SdvStore::operator=(SdvStore&&) noexcept = default;

ImageId SdvStore::open_image(std::string_view crowd, const SessionOptions& options, double opens_at,
                             double duration) {
  Transaction tx(impl_->db);
  impl_->insert_crowd.bind(1, crowd).run();
  impl_->insert_image.bind(1, crowd)
      .bind(2, opens_at)
      .bind(3, duration)
      .bind(4, options_json(options));
  impl_->insert_image.run();
  const ImageId id = impl_->db.last_insert_rowid();
  tx.commit();
  return id;
}

void SdvStore::record_votels(ImageId image, std::span<const Votel> votels) {
  if (votels.empty()) {
    return;
  }
  Transaction tx(impl_->db);
  Statement& s = impl_->insert_votel;
  for (const Votel& v : votels) {
    s.bind(1, image).bind(2, v.voter).bind(3, v.at.x).bind(4, v.at.y).bind(5, v.t);
    if (v.covariance) {
      s.bind(6, v.covariance->xx).bind(7, v.covariance->xy).bind(8, v.covariance->yy);
    }
    s.run();
  }
  tx.commit();
}

void SdvStore::close_image(ImageId image, std::string_view crowd, const ImageOutcome& outcome,
                           const LeadershipBoard& board) {
  Transaction tx(impl_->db);
  const std::size_t stored = impl_->images_of(crowd);
  if (board.images() != stored + 1) {
    throw StoreError("the leadership board of crowd '" + std::string(crowd) + "' has recorded " +
                     std::to_string(board.images()) + " images but the store holds " +
                     std::to_string(stored) + " closed ones; close_image expects exactly one more");
  }
  Statement& close = impl_->close_image;
  close.bind(1, image).bind(2, static_cast<std::int64_t>(stored)).bind(3, outcome.duration).run();
  if (impl_->db.changes() != 1) {
    throw StoreError("image " + std::to_string(image) + " is not an open voting image");
  }
  const Consensus& c = outcome.consensus;
  impl_->insert_result.bind(1, image)
      .bind(2, c.threshold)
      .bind(4, c.collaboration)
      .bind(5, format_outcome(outcome));
  if (c.majority) {
    impl_->insert_result.bind(3, *c.majority);
  }
  impl_->insert_result.run();
  std::vector<std::string> voters;
  voters.reserve(outcome.voters.size());
  for (const VoterOutcome& v : outcome.voters) {
    impl_->insert_outcome.bind(1, image)
        .bind(2, v.voter)
        .bind(3, v.at.x)
        .bind(4, v.at.y)
        .bind(5, v.arrived)
        .bind(6, v.entered_majority)
        .bind(7, v.region)
        .bind(8, v.in_majority ? 1 : 0)
        .bind(9, v.votels)
        .run();
    voters.push_back(v.voter);
  }
  for (const LeadershipBoard::VoterState& v : board.state_of(voters)) {
    Json recent = Json::array();
    for (const auto& [k, term] : v.recent) {
      recent.push_back({k, term});
    }
    impl_->upsert_leadership.bind(1, crowd)
        .bind(2, v.voter)
        .bind(3, v.low_pass)
        .bind(4, static_cast<std::int64_t>(v.low_pass_image))
        .bind(5, static_cast<std::int64_t>(v.images_voted))
        .bind(6, recent.dump())
        .run();
  }
  impl_->set_crowd_images.bind(1, crowd).bind(2, static_cast<std::int64_t>(board.images())).run();
  tx.commit();
}

std::size_t SdvStore::abandon_open_images(std::string_view crowd) {
  impl_->abandon.bind(1, crowd).run();
  return static_cast<std::size_t>(impl_->db.changes());
}

LeadershipBoard SdvStore::load_leadership(std::string_view crowd,
                                          const LeadershipOptions& options) const {
  const std::size_t images = impl_->images_of(crowd);
  std::vector<LeadershipBoard::VoterState> voters;
  Statement& s = impl_->select_leadership;
  const ResetOnExit guard(s);
  s.bind(1, crowd);
  while (s.step()) {
    LeadershipBoard::VoterState v;
    v.voter = s.column_text(0);
    v.low_pass = s.column_double(1);
    v.low_pass_image = static_cast<std::size_t>(s.column_int(2));
    v.images_voted = static_cast<std::size_t>(s.column_int(3));
    const Json recent = Json::parse(s.column_text(4), nullptr, false);
    if (recent.is_array()) {
      for (const auto& item : recent) {
        if (item.is_array() && item.size() == 2 && item[0].is_number_unsigned() &&
            item[1].is_number()) {
          v.recent.emplace_back(item[0].get<std::size_t>(), item[1].get<double>());
        }
      }
    }
    voters.push_back(std::move(v));
  }
  return LeadershipBoard::restore(options, images, std::move(voters));
}

std::size_t SdvStore::closed_images(std::string_view crowd) const {
  return impl_->images_of(crowd);
}

std::vector<Votel> SdvStore::votels(ImageId image) const {
  std::vector<Votel> out;
  Statement& s = impl_->select_votels;
  const ResetOnExit guard(s);
  s.bind(1, image);
  while (s.step()) {
    Votel v;
    v.voter = s.column_text(0);
    v.at = {s.column_double(1), s.column_double(2)};
    v.t = s.column_double(3);
    if (!s.column_null(4)) {
      v.covariance = Covariance{s.column_double(4), s.column_double(5), s.column_double(6)};
    }
    out.push_back(std::move(v));
  }
  return out;
}

std::optional<std::string> SdvStore::result(ImageId image) const {
  Statement& s = impl_->select_result;
  const ResetOnExit guard(s);
  s.bind(1, image);
  std::optional<std::string> out;
  if (s.step()) {
    out = s.column_text(0);
  }
  return out;
}

std::string SdvStore::image_state(ImageId image) const {
  Statement& s = impl_->image_state;
  const ResetOnExit guard(s);
  s.bind(1, image);
  return s.step() ? s.column_text(0) : std::string();
}

}  // namespace rapteam::sdv

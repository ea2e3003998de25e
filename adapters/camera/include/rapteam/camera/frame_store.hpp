// A SQLite record of camera sessions: each session's camera and search options, the requests that
// came (who sent them, when they arrived and left, what they asked for) and the frame chosen in
// each period. Self-describing: a session's rows carry everything needed to re-run its searches.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/workload.hpp>
#include <rapteam/core/store_error.hpp>

namespace rapteam::camera {

/// A store that cannot be opened, is not a camera store, was written by a newer schema, or failed
/// a statement (the message includes SQLite's): the one store error of rapteam, named here because
/// this library's interface throws it.
using StoreError = rapteam::StoreError;

struct StoredSession {
  std::int64_t id = 0;
  std::string label;
  Camera camera;
  double epsilon = 0;
  Algorithm algorithm = Algorithm::branch_and_bound;
};

/// What was chosen in one period.
struct PeriodFrame {
  std::uint64_t period = 0;
  Frame frame;
  double satisfaction = 0;
  std::uint64_t evaluated = 0;
  std::uint64_t lattice_points = 0;
  std::uint64_t elapsed_us = 0;  // measured by the caller; the store reads no clock
  std::uint64_t active_requests = 0;
};

/// A request as stored; departure is empty while it is still active.
struct StoredRequest {
  std::uint64_t id = 0;
  RequestSource source = RequestSource::person;
  std::uint64_t arrival = 0;
  std::optional<std::uint64_t> departure;
  Request request;
};

/// One open store file. Schema version 1 (PRAGMA user_version), WAL journal, statements prepared
/// once per store. Writes of many rows go in one transaction. Not thread-safe.
class FrameStore {
 public:
  /// Opens (creating if missing) the store at `path` (":memory:" for a temporary one). Throws
  /// StoreError for a file that is not a camera store or has a newer schema.
  explicit FrameStore(const std::string& path);
  ~FrameStore();
  FrameStore(FrameStore&&) noexcept;
  FrameStore& operator=(FrameStore&&) noexcept;

  static constexpr int kSchemaVersion = 1;
  int schema_version() const;

  /// A new session; returns its id.
  std::int64_t begin_session(std::string_view label, const Camera& camera,
                             const SearchOptions& options);
  std::optional<StoredSession> session(std::int64_t id) const;

  /// Records requests (departure may be left open with `open_ended`), all in one transaction.
  /// Ids must be unique within the session.
  void add_requests(std::int64_t session, std::span<const TimedRequest> requests,
                    bool open_ended = false);
  /// Records that request `id` left at the start of `period`.
  void set_departure(std::int64_t session, std::uint64_t id, std::uint64_t period);
  void add_frame(std::int64_t session, const PeriodFrame& frame);
  /// Records many frames in one transaction.
  void add_frames(std::int64_t session, std::span<const PeriodFrame> frames);

  std::vector<StoredRequest> requests(std::int64_t session) const;
  std::vector<PeriodFrame> frames(std::int64_t session) const;

 private:
  struct Impl;  // the connection and its prepared statements
  std::unique_ptr<Impl> impl_;
};

}  // namespace rapteam::camera

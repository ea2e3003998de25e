// SQLite persistence of spatial dynamic voting: voting images, their votels, results, each voter's
// outcome, and the leadership scores, so that a restarted process keeps every score.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/store_error.hpp>
#include <rapteam/sdv/leadership.hpp>
#include <rapteam/sdv/voting_image.hpp>
#include <rapteam/sdv/voting_session.hpp>

namespace rapteam::sdv {

/// A store could not be opened or written: the one store error of rapteam (SQLite's message and
/// the file included), named here because this library's interface throws it.
using StoreError = rapteam::StoreError;

/// Identifies one voting image in a store.
using ImageId = std::int64_t;

/// One database file holding any number of crowds (named groups of voters, each with its own
/// sequence of voting images and leadership board). The schema is versioned (PRAGMA user_version)
/// and created or checked by the constructor; the database runs in WAL mode; statements are
/// prepared once; every multi-row write is one transaction. Not thread-safe: one store per thread.
class SdvStore {
 public:
  static constexpr int kSchemaVersion = 1;

  /// Opens or creates the database. Throws StoreError if it cannot, or if the file was written
  /// with a newer schema than this build knows.
  explicit SdvStore(const std::filesystem::path& file);
  ~SdvStore();
  SdvStore(SdvStore&&) noexcept;
  SdvStore& operator=(SdvStore&&) noexcept;

  /// Starts a voting image of `crowd` (created on first use) with the options that analyse it.
  ImageId open_image(std::string_view crowd, const SessionOptions& options, double opens_at,
                     double duration);
  /// Appends votels of an open image, in one transaction.
  void record_votels(ImageId image, std::span<const Votel> votels);
  /// Closes an image: its result (the command's JSON format), every voter's outcome, the image's
  /// place in the crowd's sequence and the leadership state of its voters after `board` recorded
  /// it, all in one transaction. Throws StoreError if `board` has not recorded exactly one image
  /// more than the store holds for the crowd.
  void close_image(ImageId image, std::string_view crowd, const ImageOutcome& outcome,
                   const LeadershipBoard& board);
  /// Marks images of `crowd` left open (a process stopped mid-period) as abandoned; they never
  /// count towards leadership. Returns how many there were.
  std::size_t abandon_open_images(std::string_view crowd);

  /// The crowd's leadership board as last stored (empty for an unknown crowd).
  [[nodiscard]] LeadershipBoard load_leadership(std::string_view crowd,
                                                const LeadershipOptions& options) const;
  /// Closed images of a crowd (k).
  [[nodiscard]] std::size_t closed_images(std::string_view crowd) const;
  /// The votels of an image in arrival order.
  [[nodiscard]] std::vector<Votel> votels(ImageId image) const;
  /// The stored analysis of a closed image (JSON), if closed.
  [[nodiscard]] std::optional<std::string> result(ImageId image) const;
  /// "open", "closed" or "abandoned"; empty for an unknown image.
  [[nodiscard]] std::string image_state(ImageId image) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rapteam::sdv

// Saving a finished run so that it is never silently lost: into the store, or, when the store
// cannot take it (another program held it for longer than --db-wait, the disk is full), into a
// side store of its own next to it, which `rapteam report` reads like any other.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <rapteam/rescue_team/run_store.hpp>
#include <rapteam/rescue_team/team_run.hpp>

namespace rapteam::cli::rescue {

struct SavedRun {
  std::optional<std::int64_t> id;  ///< the run's id where it was stored; empty if nowhere
  std::string db;                  ///< the store it went to: --db, or the side store
  bool set_aside = false;          ///< true when --db refused it and `db` is the side store
};

/// "<db>.unsaved-<stamp>.db": the side store of a run --db did not take.
std::string side_store_name(const std::string& db, const std::string& stamp);

/// Saves `run` in `store` (the file `db`), as a run of `experiment` if given. If that throws,
/// says so on stderr ("rapteam CMD: could not store the run in DB: ...; it is stored in SIDE
/// instead") and saves it in a side store (a run alone there, its label naming the experiment;
/// the runs of one experiment set aside in the same second share one side store); if that fails
/// too, says that the run is not stored (its summary has been printed).
SavedRun save_run_or_set_aside(std::string_view command, rescue_team::RunStore& store,
                               const std::string& db, const rescue_team::TeamRun& run,
                               const std::string& label, const std::string& created,
                               std::optional<std::int64_t> experiment = std::nullopt);
/// The same for a run recorded elsewhere (`rapteam run --processes`).
SavedRun save_run_or_set_aside(std::string_view command, rescue_team::RunStore& store,
                               const std::string& db, const rescue_team::RunRecord& run,
                               const std::string& label, const std::string& created,
                               std::optional<std::int64_t> experiment = std::nullopt);

}  // namespace rapteam::cli::rescue

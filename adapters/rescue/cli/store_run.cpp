#include "store_run.hpp"

#include <cstdio>

#include <fmt/format.h>

namespace rapteam::cli::rescue {

namespace rt = rapteam::rescue_team;

std::string side_store_name(const std::string& db, const std::string& stamp) {
  std::string safe = stamp;
  for (char& c : safe) {
    if (c == ':') {
      c = '-';  // a name every file system takes
    }
  }
  return fmt::format("{}.unsaved-{}.db", db, safe);
}

SavedRun save_run_or_set_aside(std::string_view command, rt::RunStore& store, const std::string& db,
                               const rt::TeamRun& run, const std::string& label,
                               const std::string& created, std::optional<std::int64_t> experiment) {
  return save_run_or_set_aside(command, store, db, rt::record_of(run), label, created, experiment);
}

SavedRun save_run_or_set_aside(std::string_view command, rt::RunStore& store, const std::string& db,
                               const rt::RunRecord& run, const std::string& label,
                               const std::string& created, std::optional<std::int64_t> experiment) {
  try {
    return {store.save_run(run, label, created, experiment), db, false};
  } catch (const rt::StoreError& e) {
    const std::string side = side_store_name(db, created);
    try {
      // A new file of its own: nobody else holds it, so it waits for nobody.
      rt::RunStore aside(side, {.read_only = false, .lock_wait = std::chrono::milliseconds(0)});
      const std::int64_t id = aside.save_run(run, label, created);
      std::fprintf(stderr,
                   "rapteam %.*s: could not store the run in %s: %s; it is stored in %s instead "
                   "(rapteam report %s --run %lld)\n",
                   static_cast<int>(command.size()), command.data(), db.c_str(), e.what(),
                   side.c_str(), side.c_str(), static_cast<long long>(id));
      return {id, side, true};
    } catch (const rt::StoreError& f) {
      std::fprintf(stderr,
                   "rapteam %.*s: could not store the run in %s: %s; nor in %s: %s; the run is "
                   "not stored (its summary is printed)\n",
                   static_cast<int>(command.size()), command.data(), db.c_str(), e.what(),
                   side.c_str(), f.what());
      return {std::nullopt, db, false};
    }
  }
}

}  // namespace rapteam::cli::rescue

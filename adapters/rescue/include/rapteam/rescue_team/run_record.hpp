// Everything the store keeps of one run (RunStore::save_run), apart from where it came from: an
// in-process TeamRun (record_of), or a run across processes (`rapteam run --processes`), whose
// simulator writes its part as JSON (record_to_json) and whose proxies report the rest.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <rapteam/rescue_team/role_journal.hpp>
#include <rapteam/rescue_team/team_run.hpp>

namespace rapteam::rescue_team {

struct RunRecord {
  RunSummary summary;
  /// False when a person played the chief: the run cannot be replayed from its files.
  bool replayable = true;
  std::string scenario_xml;
  std::string plans_xml;
  std::string roster_xml;
  std::vector<StepSample> steps;
  std::vector<UnitSample> units;
  std::vector<std::string> unit_names;  ///< by rescue::UnitId
  std::vector<FireChange> fires;
  std::vector<RoleEvent> role_events;
};

/// What `run` would be stored as.
RunRecord record_of(const TeamRun& run);

/// The record as one JSON object (the summary as summary_to_json writes it), and back; nullopt
/// when `json` is not such an object.
std::string record_to_json(const RunRecord& record);
std::optional<RunRecord> record_from_json(const std::string& json);

}  // namespace rapteam::rescue_team

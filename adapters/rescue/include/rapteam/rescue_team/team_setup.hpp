// The rescue team's program: the plans of plans/rescue/ (compiled into the library) and a roster
// built for a team composition - brigades, robots, paramedics and a fire chief - in code (a team
// of any size the scenario allows, with no XML text and its size limit in between), and written
// as roster XML (docs/roster.md) so that the roster a run used can be stored beside it.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/top/loader.hpp>

namespace rapteam::rescue_team {

/// The id of the fire chief in generated rosters.
inline constexpr std::string_view kChiefId = "fire-chief";
/// The id of the crowd RAP (TeamParameters::crowd) in generated rosters.
inline constexpr std::string_view kCrowdId = "crowd";
/// The ids of the camera over the city (TeamParameters::camera): its director and the camera.
inline constexpr std::string_view kDirectorId = "city-camera-director";
inline constexpr std::string_view kCameraId = "city-camera";
/// The team every generated roster and the plans name.
inline constexpr std::string_view kTeamName = "Response Team";

/// One plan file as shipped: its name (as in plans/rescue/) and text.
struct PlanText {
  std::string_view file;
  std::string_view xml;
};
/// Fight Fire (seed 003, Figure 2, unchanged), Search Building, Rescue Civilian.
const std::vector<PlanText>& rescue_plans();
/// The plans a team with these parameters runs: the above, Determine Priority when it has a
/// crowd (params.crowd.enabled), and Watch Fire when it has a camera (params.camera.enabled).
const std::vector<PlanText>& rescue_plans(const TeamParameters& params);

/// rescue_plans(params) as one library. Throws rapteam::LoadError if they do not load (a build
/// mistake).
std::shared_ptr<const top::PlanLibrary> load_rescue_plans(const TeamParameters& params = {});

/// The roster of a team: brigade-1..N (agents, FightFire, autonomous), robot-1..N
/// (SearchBuilding, AssistRescue), paramedic-1..N (TreatCivilian), and the fire chief (a person,
/// the allocation expert, who performs the allocation roles he takes: Perform="ask") unless
/// params.chief.mode is None, and with params.crowd.enabled the crowd (kCrowdId: a crowd RAP,
/// Adapter="sdv.crowd", DeterminePriority), and with params.camera.enabled the camera over the
/// city (kDirectorId: a camera.director with WatchFire commanding kCameraId, a camera.ptz whose
/// panorama is `city`). maxAsked is params.max_asked, else 100%. Throws std::invalid_argument for
/// a camera without a city extent.
struct CityExtent {
  double width_m = 0.0;
  double height_m = 0.0;
};
/// Built in code, so nothing is parsed and no document limit applies. The crowd's and the
/// camera's RAPs are located at the scenario's <Crowd> and <Camera> (CrowdParams::where,
/// CameraParams::where), so that a mistake an adapter finds in them names the user's file and
/// line.
top::Roster make_roster(const rescue::TeamComposition& team, const TeamParameters& params,
                        CityExtent city = {});

/// A roster as roster XML that load_roster reads back to the same teams and RAPs.
std::string roster_to_xml(const top::Roster& roster);

/// roster_to_xml(make_roster(...)): the text a run stores beside itself.
std::string make_roster_xml(const rescue::TeamComposition& team, const TeamParameters& params,
                            CityExtent city = {});

}  // namespace rapteam::rescue_team

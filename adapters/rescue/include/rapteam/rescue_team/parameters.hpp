// The parameters of a rescue team run that are not the city's: how long a step is, how the fire
// chief is played, maxAsked, and what the brigades' capability model and adapters do. Together
// with rescue::Scenario (the city) they are everything a run depends on; a scenario file holds
// both (docs/rescue.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include <rapteam/rescue/scenario.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::rescue_team {

/// A simulated fire chief (seed 003, Table 3): a person who answers some of the role-allocation
/// tasks the proxies hand him, after a while, and chooses among the brigades by what his view
/// (RapContext::teammates) shows him, more or less well.
struct ChiefProfile {
  std::string name = "B";
  /// Chance that he acts on a task at all; the rest he holds until it is filled or its plan ends.
  double response_probability = 0.56;
  /// Mean seconds from receiving a task to acting on it (each delay is drawn uniformly from half
  /// to one and a half times this).
  double response_delay_s = 30.0;
  /// Chance that he picks the best brigade his view shows (free first, then most capable);
  /// otherwise he picks one of the capable teammates at random.
  double decision_quality = 0.8;
  /// Overload (seed 003, section 2: "too many role allocation decisions can overload him"): each
  /// delay is multiplied by 1 + q / overload_queue, q the tasks he holds or has yet to act on
  /// when a task arrives; 0: no overload.
  double overload_queue = 5.0;
  /// Whether he moves a busy brigade to a more important fire when none is free (seed 003,
  /// section 4.2's example); the task's p_r must exceed the brigade's current fire's by more
  /// than `reassign_margin` (the runtime's SwapMargin, 20%).
  bool reassign = true;
  double reassign_margin = 0.2;
};

/// How the chief derives a fire's priority p_r (seed 003, 4.1.2) from what headquarters told
/// him (docs/rescue.md, "The seed's experiment in the seed's regime"): an occupied building gets
/// occupied_base + occupied_span x min(1, trapped / occupied_full); an empty one empty_base +
/// empty_span x min(1, value / value_full_m2); with a camera, plus severity_step per fieryness
/// class seen burning (1-3); with a crowd, the crowd's priority when higher. Clamped to [0, 1].
struct PriorityRule {
  double occupied_base = 0.9;
  double occupied_span = 0.1;
  int occupied_full = 5;
  double empty_base = 0.2;
  double empty_span = 0.5;
  double value_full_m2 = 1000.0;
  double severity_step = 0.05;
};

/// How the fire chief is played.
enum class ChiefMode {
  Simulated,   ///< a ChiefProfile plays him
  Terminal,    ///< a real person at the terminal picks brigades for each pending task
  Web,         ///< a real person at the console page (WebChief); his proxy takes back late tasks
  Autonomous,  ///< his proxy performs his allocation roles itself (Perform="autonomous")
  None,        ///< the team has no fire chief
};

/// The three chiefs of seed 003, Table 3: A answers about half as often as B; C about as often as
/// A and performs about as many tasks as B but chooses worse. The seed reports their outcomes
/// only (score, tasks performed, % performed); these settings are ours, chosen to reproduce those
/// differences, and documented in docs/rescue.md.
ChiefProfile chief_a();
ChiefProfile chief_b();
ChiefProfile chief_c();

struct ChiefSpec {
  ChiefMode mode = ChiefMode::Simulated;
  ChiefProfile profile = chief_b();
  /// Web: the seconds of team time he has for a task before his proxy takes it back
  /// (Perform="ask-then-decide" with this Timeout; the roster default, 30 s).
  double timeout_s = 30.0;
  /// Web: the file with his sign-in token (the scenario's <Coordination ChiefTokenFile>, from the
  /// scenario file's folder); the generated roster gives it to him as <Web TokenFile>. Empty:
  /// none (`--web-token`, or a generated token).
  std::string token_file;
  /// Where ChiefTokenFile is written (for an error about its file).
  SourceLocation token_where;

  /// "simulated-a", "simulated-b", "simulated-c", "terminal", "web", "autonomous", "none".
  std::string str() const;
  /// The same forms; nullopt for anything else.
  static std::optional<ChiefSpec> parse(std::string_view text);
};

/// The brigades' capability (seed 003, 4.1.1): c = exp(-d / distance_scale_m) x water factor, where
/// d is the road distance from the brigade's last reported position to the fire and the water
/// factor falls linearly from 1 (at least `full_enough_litres` in the tank) to `empty_tank_floor`
/// (an empty tank: it must refill first, but can still come).
struct CapabilityParams {
  std::optional<double> distance_scale_m;  ///< default: the scenario's capability_distance_scale_m
  double empty_tank_floor = 0.1;
  int full_enough_litres = 2500;
};

/// The "determine priority" coordination role filled by a crowd (docs/sdv.md, "Determine
/// priority"): simulated people, one crowd RAP, vote on the city map; the fires inside the
/// majority consensus region get a higher priority. Off unless a scenario has <Crowd>, so the
/// seed's experiment is unchanged.
struct CrowdParams {
  bool enabled = false;
  /// A voting round opens after a step in which fires burn, at most once per this many steps.
  int every_steps = 5;
  /// How long each round's voting period lasts, in seconds (seed 000, section V: 30 s).
  double period_s = 30.0;
  /// The priority of the fire-fighting roles of a fire inside the consensus region; the others
  /// keep the plan's (Fight Fire: 0.5).
  double priority = 0.9;
  /// The simulated people (sdv_adapter::SimulatedCrowd): leaders aim at the burning building
  /// with the most at stake, followers copy the emerging consensus, noise clicks anywhere.
  int leaders = 3;
  int followers = 12;
  int noise = 5;
  /// The <Crowd> element that set these (empty when no file did): where a mistake in the crowd
  /// RAP the roster gets from them is reported.
  SourceLocation where;
};

/// A camera over the city (issue 5, docs/rescue.md "The camera over the city"): a simulated
/// pan-tilt-zoom camera whose panorama is the city's extent and a camera director (seed 002) that
/// frames the burning buildings (one Watch Fire plan per fire) and the fires the chief holds
/// allocation tasks for. Fires inside the current frame are what the chief sees of their severity.
/// Off unless a scenario has <Camera>, so the seed's experiment is unchanged.
struct CameraParams {
  bool enabled = false;
  /// Frame sizes in metres per aspect unit: a 4:3 frame of size z is 4z x 3z metres. ZMin is the
  /// sharpest view (25: 100 x 75 m, two blocks), ZMax the widest (100: 400 x 300 m).
  double zmin = 25.0;
  double zmax = 100.0;
  /// Seconds between the director's frames. Seed 002 (V-B) frames every second, its camera's
  /// servo time; here the chief's view takes the latest frame once per 30 s step, so three frames
  /// a step tell him the same and cost a tenth (each search is several ms on a city-wide
  /// panorama with hundreds of requests).
  double period_s = 10.0;
  /// Seconds the camera takes for a move.
  double servo_s = 1.0;
  /// The search's approximation bound (seed 002's field deployments: 0.1).
  double eps = 0.1;
  /// The rectangle, in metres, each fire asks to see, centred on its building, at frame size
  /// zmin.
  double request_width_m = 40.0;
  double request_height_m = 30.0;
  /// The <Camera> element that set these (empty when no file did): where a mistake in the camera
  /// RAPs the roster gets from them is reported.
  SourceLocation where;
};

struct TeamParameters {
  /// Simulated seconds per scenario step (seed 003, 5.2: "each step taking 30 seconds"); the
  /// proxies run this long between steps.
  double step_seconds = 30.0;
  /// Overrides the roster's maxAsked (the experiment's dimension); the roster's default is 100%.
  std::optional<top::MaxAsked> max_asked;
  ChiefSpec chief;
  /// How the chief turns headquarters' reports into priorities.
  PriorityRule priority_rule;
  CapabilityParams capability;
  /// A brigade tells its proxy of at most this many fires in view per step (the nearest): what it
  /// can usefully report over a radio, and what keeps a city ablaze from flooding its proxy.
  int fires_reported = 5;
  /// Headquarters' alarm line ("a fire chief is at headquarters collecting information from a
  /// variety of sources", seed 003 section 4.2): a building that starts burning, or stops, is
  /// reported to the fire chief's proxy this many steps later; negative: no alarms.
  int alarm_delay_steps = 2;
  /// A brigade without a role refills when its tank is below this share.
  double refill_below = 0.3;
  /// One-way latency of every proxy-to-proxy link, in milliseconds.
  double link_latency_ms = 10.0;
  /// STEAM's communicate? rule for the team (roster <Communication>): facts go to every teammate
  /// while p x this > teammates x cost of a message (1). 20 tells teams of up to 20.
  double cost_of_miscoordination = 20.0;
  /// maxAsked = infinite: seconds between rounds of passing an unfilled role among the brigades.
  double recirculation_delay_s = 10.0;
  /// The crowd that determines priorities, if any.
  CrowdParams crowd;
  /// The camera over the city, if any.
  CameraParams camera;
  /// Seed for the simulated chief's choices and the network (the city has its own).
  std::optional<std::uint64_t> team_seed;  ///< default: the scenario's seed
};

/// A scenario file: the city and the team's parameters.
struct ScenarioFile {
  rescue::Scenario scenario;
  TeamParameters team;
};

}  // namespace rapteam::rescue_team

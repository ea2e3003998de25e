// The camera over the city (issue 5's coordination role in the rescue team; docs/rescue.md, "The
// camera over the city"): a simulated pan-tilt-zoom camera whose panorama is the city's extent,
// and a camera director (rapteam::camera_adapter, seed 002) that every period picks the frame
// serving the team's requests best: one per burning building (the Watch Fire plan, whose role the
// director fills) and one per fire the chief holds an allocation task for (FireWatcher). What the
// camera sees feeds the chief's view of a fire's severity: each step, every fire inside the frame
// the director last chose gets its true fire state in a FireSeverity belief at his proxy; fires
// outside keep what he last heard (headquarters' alarm, or an earlier frame).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string_view>

#include <rapteam/camera/problem.hpp>
#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/core/belief.hpp>
#include <rapteam/proxy/simulated_team.hpp>
#include <rapteam/rescue/simulation.hpp>
#include <rapteam/rescue_team/chief.hpp>
#include <rapteam/rescue_team/parameters.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::rescue_team {

/// The class of the chief's view of a fire's severity: identity and `location` the building key,
/// `fieryness` the fire state's number (0-8, RoboCup Rescue's), `state` its name, `step` the
/// scenario step it was seen at, `source` "camera" or "alarm". No `extinguished` field: no plan
/// starts from it.
inline constexpr std::string_view kFireSeverityClass = "FireSeverity";

/// A Fire belief about `building`: location (its key) and extinguished, and with `position` the
/// building's centre as reals rounded to the metre (x, y: what Watch Fire binds), so that every
/// reporter of one fire names the same plan.
[[nodiscard]] Belief fire_belief(const rescue::City& city, rescue::BuildingId building,
                                 bool extinguished, bool position);

/// What the chief's proxy holds of a fire's severity.
struct SeverityView {
  rescue::FireState state = rescue::FireState::Unburnt;
  int step = 0;
  bool from_camera = false;  ///< false: from headquarters' alarm
};

/// The chief's view of `building`'s severity at his proxy (kFireSeverityClass), if he has one.
/// The team must have a fire chief (kChiefId).
[[nodiscard]] std::optional<SeverityView> chief_severity(const proxy::SimulatedTeam& team,
                                                         rescue::BuildingId building);

class CityCamera final : public FireWatcher {
 public:
  /// `sim` must outlive this. `has_chief`: whether the team has a fire chief whose view to feed.
  CityCamera(const rescue::Simulation& sim, CameraParams params, bool has_chief);
  ~CityCamera() override;
  CityCamera(const CityCamera&) = delete;
  CityCamera& operator=(const CityCamera&) = delete;

  /// The adapter of the director or the camera (the generated roster's kDirectorId, kCameraId),
  /// or null for any other RAP. `roster` is the team's; the same one on every call. Throws as
  /// camera_adapter::CameraAdapters::make does.
  std::unique_ptr<RapAdapter> make_adapter(const top::RapSpec& spec,
                                           const std::shared_ptr<const top::Roster>& roster);
  /// Once the team is built and started.
  void attach(proxy::SimulatedTeam& team);

  /// FireWatcher: the chief asks to see the building of a task he holds (a person's request
  /// around its centre at frame size zmin), until he no longer holds it. On the team's executor.
  void watch(const RoleRef& task, rescue::BuildingId building) override;
  void unwatch(const RoleRef& task) override;

  /// A call to headquarters about `building` at scenario step `step`: the chief's view gets the
  /// state the caller reports (the simulator's now).
  void alarm(rescue::BuildingId building, int step);
  /// After the city advanced scenario step `step`, before the proxies run for it: every building
  /// inside the frame the camera was last told (the director's latest) that is on fire or that
  /// the chief has a view of gets its state now in his view.
  void look(int step);

  /// The director's latest frame, if a period ran.
  [[nodiscard]] std::optional<camera::Frame> frame() const;
  /// What the director's latest frame covers of the city, in metres (camera::frame_box), if a
  /// period ran.
  [[nodiscard]] std::optional<camera::Box> frame_box() const;
  /// Whether `building`'s centre is inside the director's latest frame.
  [[nodiscard]] bool sees(rescue::BuildingId building) const;
  /// The director (null before its adapter was made, or without one) and the simulated camera.
  [[nodiscard]] camera_adapter::CameraDirector* director() const { return director_; }
  [[nodiscard]] std::shared_ptr<camera_adapter::SimulatedPtz> camera() const;
  /// Requests the chief has open.
  [[nodiscard]] std::size_t chief_requests() const { return chief_requests_.size(); }

 private:
  void tell_chief(rescue::BuildingId building, int step, bool from_camera);

  const rescue::Simulation& sim_;
  CameraParams params_;
  bool has_chief_;
  std::unique_ptr<camera_adapter::CameraAdapters> adapters_;
  camera_adapter::CameraDirector* director_ = nullptr;  // owned by its proxy
  proxy::SimulatedTeam* team_ = nullptr;
  std::map<RoleRef, camera_adapter::RequestId> chief_requests_;
  std::set<rescue::BuildingId> known_;  // buildings the chief has a view of
};

}  // namespace rapteam::rescue_team

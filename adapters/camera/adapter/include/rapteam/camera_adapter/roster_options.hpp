// Camera RAPs configured from their roster entries (docs/frame-selection.md, "The camera
// director"): <Rap Adapter="camera.director"> and <Rap Adapter="camera.ptz"> with <Parameter>s,
// and a factory that makes both for a roster, linking each director to the camera it commands.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include <rapteam/camera_adapter/camera_rap.hpp>
#include <rapteam/camera_adapter/director.hpp>
#include <rapteam/core/parameters.hpp>
#include <rapteam/proxy/adapter_registry.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::camera_adapter {

inline constexpr std::string_view kDirectorAdapter = "camera.director";
inline constexpr std::string_view kCameraAdapter = "camera.ptz";

/// A simulated camera's settings from a camera.ptz entry: w, h, zmin, zmax, kx, ky (defaults
/// those of seed 002, section V), servo (seconds, default 1), x, y, z (where it starts), belief
/// (default CameraState), points (default PointCamera).
struct CameraSpec {
  camera::Camera ranges{500, 500, 40, 80, 4, 3};
  Duration servo = std::chrono::seconds(1);
  std::optional<camera::Frame> start;
  std::string state_class = "CameraState";
  std::string point_capability = "PointCamera";
};

/// Throws std::invalid_argument naming the roster position, the RAP and the parameter for an
/// unknown parameter (a near miss suggested) or a bad value.
[[nodiscard]] CameraSpec camera_spec(const top::RapSpec& spec);

/// A director's options from a camera.director entry: name, period (s, default 1), eps (0.1),
/// algorithm (bnb | lattice), threads (0 = all cores), w, h, zmin, zmax, kx, ky (default: those
/// of the camera it commands, else seed 002's), watches (capabilities of roles that become
/// requests; default every capability the roster gives it), x-field, y-field, z-field (x, y, z),
/// request-width (40), request-height (30), request-z (zmin), belief (CameraFrame),
/// coverage-belief (none), store (a SQLite file), camera (the id of the camera.ptz RAP it
/// commands). `camera` is resolved by CameraAdapters, not here; `roster` gives its ranges. Throws
/// as camera_spec, and camera::StoreError when the store cannot be opened.
[[nodiscard]] DirectorOptions director_options(const top::RapSpec& spec,
                                               const top::Roster* roster = nullptr);

/// Makes the adapters of a roster's camera RAPs: a SimulatedPtz and a CameraRap for each
/// camera.ptz entry, a CameraDirector for each camera.director entry, commanding the simulated
/// camera its `camera` parameter names. Use make() as (part of) a team's AdapterFactory. The
/// cameras are shared: they live as long as this object or the adapters using them.
/// What a program gives directors beyond their roster parameters.
struct DirectorDefaults {
  /// The store of directors whose entry has no `store` parameter (null: none).
  std::shared_ptr<camera::FrameStore> store;
  /// DirectorOptions::stopwatch of every director.
  std::function<Duration()> stopwatch;
};

class CameraAdapters {
 public:
  explicit CameraAdapters(std::shared_ptr<const top::Roster> roster,
                          DirectorDefaults defaults = {});

  /// The adapter for a camera RAP, or null for any other RAP. Throws as director_options does,
  /// and std::invalid_argument for a `camera` that is not a camera.ptz RAP of the roster.
  std::unique_ptr<RapAdapter> make(const top::RapSpec& spec);

  /// The simulated camera of a camera.ptz RAP (made on first use), or null.
  std::shared_ptr<SimulatedPtz> camera(std::string_view id);
  /// The director made for a RAP, or null. Valid while that adapter lives.
  CameraDirector* director(std::string_view id) const;

 private:
  std::shared_ptr<const top::Roster> roster_;
  DirectorDefaults defaults_;
  std::map<std::string, std::shared_ptr<SimulatedPtz>, std::less<>> cameras_;
  std::map<std::string, CameraDirector*, std::less<>> directors_;
};

/// The parameters a camera RAP (kCameraAdapter) and a director (kDirectorAdapter) read, each with
/// its type, range, default and meaning; `rapteam adapters` lists them.
[[nodiscard]] const AdapterManifest& camera_manifest();
[[nodiscard]] const AdapterManifest& director_manifest();

/// Registers kCameraAdapter and kDirectorAdapter into `registry`. Each roster a team is built
/// from gets its own CameraAdapters (so a director commands the camera its roster names), with
/// `defaults` for every director.
void register_adapters(proxy::AdapterRegistry& registry, DirectorDefaults defaults = {});
/// The same through `adapters`, for a program that reaches the cameras and directors it made.
void register_adapters(proxy::AdapterRegistry& registry, std::shared_ptr<CameraAdapters> adapters);

}  // namespace rapteam::camera_adapter

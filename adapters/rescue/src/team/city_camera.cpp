#include <cmath>
#include <stdexcept>

#include <rapteam/rescue_team/city_camera.hpp>
#include <rapteam/rescue_team/names.hpp>
#include <rapteam/rescue_team/team_setup.hpp>

namespace rapteam::rescue_team {

namespace {
bool contains(const camera::Box& view, const rescue::Point& at) {
  return at.x >= view.xmin && at.x <= view.xmax && at.y >= view.ymin && at.y <= view.ymax;
}
}  // namespace

Belief fire_belief(const rescue::City& city, rescue::BuildingId building, bool extinguished,
                   bool position) {
  const std::string key = building_key(building);
  Belief b("Fire", key);
  b.set(std::string(field::location), key).set("extinguished", extinguished);
  if (position) {
    const rescue::Point& at = city.building(building).centre;
    b.set(std::string(field::x), std::round(at.x)).set(std::string(field::y), std::round(at.y));
  }
  return b;
}

std::optional<SeverityView> chief_severity(const proxy::SimulatedTeam& team,
                                           rescue::BuildingId building) {
  const auto* record = team.proxy(kChiefId).belief(kFireSeverityClass, building_key(building));
  if (record == nullptr) {
    return std::nullopt;
  }
  const auto* fieryness = record->belief.get("fieryness");
  const auto* step = record->belief.get("step");
  const auto* source = record->belief.get("source");
  if (fieryness == nullptr || step == nullptr || source == nullptr) {
    return std::nullopt;
  }
  const auto n = std::get<std::int64_t>(*fieryness);
  if (n < 0 || n >= rescue::kFireStateCount) {
    return std::nullopt;
  }
  return SeverityView{static_cast<rescue::FireState>(n),
                      static_cast<int>(std::get<std::int64_t>(*step)),
                      std::get<std::string>(*source) == "camera"};
}

CityCamera::CityCamera(const rescue::Simulation& sim, CameraParams params, bool has_chief)
    : sim_(sim), params_(params), has_chief_(has_chief) {}

CityCamera::~CityCamera() = default;

std::unique_ptr<RapAdapter> CityCamera::make_adapter(
    const top::RapSpec& spec, const std::shared_ptr<const top::Roster>& roster) {
  if (spec.id != kDirectorId && spec.id != kCameraId) {
    return nullptr;
  }
  if (!adapters_) {
    adapters_ = std::make_unique<camera_adapter::CameraAdapters>(roster);
  }
  auto adapter = adapters_->make(spec);
  if (spec.id == kDirectorId) {
    director_ = adapters_->director(kDirectorId);
  }
  return adapter;
}

void CityCamera::attach(proxy::SimulatedTeam& team) {
  team_ = &team;
}

void CityCamera::watch(const RoleRef& task, rescue::BuildingId building) {
  if (director_ == nullptr) {
    return;
  }
  unwatch(task);
  const rescue::Point& at = sim_.city().building(building).centre;
  const double hw = params_.request_width_m / 2;
  const double hh = params_.request_height_m / 2;
  camera_adapter::FrameRequest request{
      camera::RequestSource::person, std::string(kChiefId),
      camera::Request{camera::Polygon::rectangle({at.x - hw, at.y - hh, at.x + hw, at.y + hh}),
                      params_.zmin},
      std::nullopt};
  chief_requests_[task] = director_->submit(std::move(request));
}

void CityCamera::unwatch(const RoleRef& task) {
  const auto it = chief_requests_.find(task);
  if (it == chief_requests_.end()) {
    return;
  }
  if (director_ != nullptr) {
    director_->cancel(it->second);
  }
  chief_requests_.erase(it);
}

void CityCamera::alarm(rescue::BuildingId building, int step) {
  tell_chief(building, step, false);
}

void CityCamera::look(int step) {
  const auto seen = frame();
  if (!seen) {
    return;
  }
  const camera::Box view = camera::frame_box(director_->options().camera, *seen);
  for (const auto& b : sim_.city().buildings()) {
    if (contains(view, b.centre) &&
        (rescue::is_on_fire(sim_.fire_state(b.id)) || known_.contains(b.id))) {
      tell_chief(b.id, step, true);
    }
  }
}

void CityCamera::tell_chief(rescue::BuildingId building, int step, bool from_camera) {
  if (!has_chief_ || team_ == nullptr) {
    return;
  }
  known_.insert(building);
  const rescue::FireState state = sim_.fire_state(building);
  const std::string key = building_key(building);
  Belief b(std::string(kFireSeverityClass), key);
  b.set(std::string(field::location), key)
      .set("fieryness", static_cast<std::int64_t>(state))
      .set("state", std::string(rescue::to_string(state)))
      .set("step", static_cast<std::int64_t>(step))
      .set("source", from_camera ? "camera" : "alarm");
  team_->sense(kChiefId, std::move(b));
}

std::optional<camera::Frame> CityCamera::frame() const {
  if (director_ == nullptr || director_->last() == nullptr) {
    return std::nullopt;
  }
  return director_->last()->result.frame;
}

std::optional<camera::Box> CityCamera::frame_box() const {
  const auto seen = frame();
  if (!seen) {
    return std::nullopt;
  }
  return camera::frame_box(director_->options().camera, *seen);
}

bool CityCamera::sees(rescue::BuildingId building) const {
  const auto seen = frame();
  if (!seen) {
    return false;
  }
  const camera::Box view = camera::frame_box(director_->options().camera, *seen);
  return contains(view, sim_.city().building(building).centre);
}

std::shared_ptr<camera_adapter::SimulatedPtz> CityCamera::camera() const {
  return adapters_ ? adapters_->camera(kCameraId) : nullptr;
}

}  // namespace rapteam::rescue_team

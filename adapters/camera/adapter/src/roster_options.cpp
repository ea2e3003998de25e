#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/core/diagnostic.hpp>

namespace rapteam::camera_adapter {

namespace {

using Type = ParameterType;
using Parameters = ParameterReader;

constexpr double kBig = 1e12;  // well inside what rapteam::camera accepts as a coordinate

ParameterSpec positive(std::string name, std::string default_value, std::string doc) {
  return {.name = std::move(name),
          .type = Type::Number,
          .low = 0,
          .low_open = true,
          .high = kBig,
          .default_value = std::move(default_value),
          .doc = std::move(doc),
          .expects = "a positive number"};
}

ParameterSpec name_of(std::string name, std::string default_value, std::string doc) {
  return {.name = std::move(name),
          .may_be_empty = false,
          .default_value = std::move(default_value),
          .doc = std::move(doc)};
}

// The camera's ranges (camera::Camera), read by both adapters.
std::vector<ParameterSpec> range_parameters() {
  const camera::Camera c = CameraSpec{}.ranges;
  auto side = [](std::string name, double value, std::string doc) {
    return ParameterSpec{.name = std::move(name),
                         .type = Type::Number,
                         .low = 0,
                         .high = kBig,
                         .default_value = fmt::format("{}", value),
                         .doc = std::move(doc),
                         .expects = "a number from 0 to 10^12"};
  };
  return {side("w", c.w, "width of the area the camera can frame"),
          side("h", c.h, "height of that area"),
          positive("zmin", fmt::format("{}", c.zmin), "the narrowest frame's width (most zoom)"),
          positive("zmax", fmt::format("{}", c.zmax), "the widest frame's width"),
          positive("kx", fmt::format("{}", c.kx), "frame width per unit of zoom"),
          positive("ky", fmt::format("{}", c.ky), "frame height per unit of zoom")};
}

AdapterManifest make_camera_manifest() {
  AdapterManifest m;
  m.name = std::string(kCameraAdapter);
  m.doc = "a simulated pan-tilt-zoom camera (rapteam::camera_adapter::CameraRap)";
  m.parameters = range_parameters();
  const std::vector<ParameterSpec> more = {
      {.name = "servo",
       .type = Type::Number,
       .low = 0,
       .high = 1e6,
       .default_value = "1",
       .doc = "seconds the camera takes to move",
       .expects = "a number of seconds from 0"},
      {.name = "x",
       .type = Type::Number,
       .low = -kBig,
       .high = kBig,
       .default_value = "w/2",
       .doc = "the starting frame's centre",
       .expects = "a number"},
      {.name = "y",
       .type = Type::Number,
       .low = -kBig,
       .high = kBig,
       .default_value = "h/2",
       .doc = "the starting frame's centre",
       .expects = "a number"},
      positive("z", "zmax", "the starting frame's width"),
      name_of("belief", CameraSpec{}.state_class, "the class of the belief it posts its frame as"),
      name_of("points", CameraSpec{}.point_capability, "the capability of the roles that point it"),
  };
  m.parameters.insert(m.parameters.end(), more.begin(), more.end());
  return m;
}

AdapterManifest make_director_manifest() {
  AdapterManifest m;
  m.name = std::string(kDirectorAdapter);
  m.doc = "chooses a camera's frame for many requests (rapteam::camera_adapter::CameraDirector)";
  m.parameters = {
      name_of("name", "the RAP's id", "the director's name in the store"),
      {.name = "period",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .high = 1e6,
       .default_value = "1",
       .doc = "seconds between frame choices",
       .expects = "a positive number of seconds"},
      {.name = "eps",
       .type = Type::Number,
       .low = 0,
       .low_open = true,
       .high = 1,
       .high_open = true,
       .default_value = "0.1",
       .doc = "the search's approximation bound",
       .expects = "a number between 0 and 1"},
      {.name = "algorithm",
       .choices = {"bnb", "lattice"},
       .default_value = "bnb",
       .doc = "the frame search",
       .expects = "'bnb' (Algorithm 2) or 'lattice' (Algorithm 1)"},
      {.name = "threads",
       .type = Type::Integer,
       .low = 0,
       .high = 256,
       .default_value = "0",
       .doc = "search threads (0: one per core)",
       .expects = "a whole number from 0 to 256"},
  };
  for (auto& p : range_parameters()) {
    p.default_value = "the camera's, else " + p.default_value;
    m.parameters.push_back(std::move(p));
  }
  const std::vector<ParameterSpec> more = {
      {.name = "watches",
       .type = Type::Words,
       .default_value = "every capability it has",
       .doc = "the capabilities of the roles it frames"},
      name_of("x-field", "x", "the role binding's field for x"),
      name_of("y-field", "y", "the role binding's field for y"),
      name_of("z-field", "z", "the role binding's field for the wanted width"),
      positive("request-width", "40", "the width a role's request asks to see"),
      positive("request-height", "30", "the height a role's request asks to see"),
      positive("request-z", "zmin", "the frame width a role's request asks for"),
      name_of("belief", "CameraFrame", "the class of the belief it posts each frame as"),
      {.name = "coverage-belief", .doc = "the class of a coverage belief (none when empty)"},
      {.name = "store", .doc = "an SQLite file that keeps every request and frame"},
      {.name = "camera", .doc = "the id of the camera.ptz RAP it commands"},
  };
  m.parameters.insert(m.parameters.end(), more.begin(), more.end());
  return m;
}

camera::Camera read_ranges(const Parameters& p, camera::Camera c) {
  c.w = p.number("w", c.w);
  c.h = p.number("h", c.h);
  c.zmin = p.number("zmin", c.zmin);
  c.zmax = p.number("zmax", c.zmax);
  c.kx = p.number("kx", c.kx);
  c.ky = p.number("ky", c.ky);
  if (auto why = camera::check_camera(c)) {
    p.fail(*why);
  }
  return c;
}

}  // namespace

const AdapterManifest& camera_manifest() {
  static const AdapterManifest manifest = make_camera_manifest();
  return manifest;
}

const AdapterManifest& director_manifest() {
  static const AdapterManifest manifest = make_director_manifest();
  return manifest;
}

void register_adapters(proxy::AdapterRegistry& registry, DirectorDefaults defaults) {
  // One CameraAdapters per roster a team is built from, so that each director finds the camera
  // its roster names; made afresh when the registry builds a team from another roster.
  struct PerRoster {
    DirectorDefaults defaults;
    std::weak_ptr<const top::Roster> roster;
    std::shared_ptr<CameraAdapters> adapters;
  };
  auto state = std::make_shared<PerRoster>();
  state->defaults = std::move(defaults);
  auto make = [state](const top::RapSpec& spec, const std::shared_ptr<const top::Roster>& roster) {
    if (state->adapters == nullptr || state->roster.lock() != roster) {
      state->adapters = std::make_shared<CameraAdapters>(roster, state->defaults);
      state->roster = roster;
    }
    return state->adapters->make(spec);
  };
  registry.add(camera_manifest(), make);
  registry.add(director_manifest(), make);
}

void register_adapters(proxy::AdapterRegistry& registry, std::shared_ptr<CameraAdapters> adapters) {
  if (!adapters) {
    throw std::invalid_argument("register_adapters needs a CameraAdapters");
  }
  auto make = [adapters](const top::RapSpec& spec,
                         const std::shared_ptr<const top::Roster>& /*roster*/) {
    return adapters->make(spec);
  };
  registry.add(camera_manifest(), make);
  registry.add(director_manifest(), make);
}

CameraSpec camera_spec(const top::RapSpec& spec) {
  const Parameters p(camera_manifest(), spec.parameters, spec.where, "camera RAP", spec.id);
  CameraSpec c;
  c.ranges = read_ranges(p, c.ranges);
  const auto servo = checked_seconds(p.number("servo", 1.0));
  if (!servo) {
    p.fail("parameter 'servo' must be at most 1e9 seconds");
  }
  c.servo = *servo;
  if (p.text("x") || p.text("y") || p.text("z")) {
    c.start = camera::Frame{p.number("x", c.ranges.w / 2), p.number("y", c.ranges.h / 2),
                            p.number("z", c.ranges.zmax)};
  }
  c.state_class = p.string("belief", c.state_class);
  c.point_capability = p.string("points", c.point_capability);
  return c;
}

DirectorOptions director_options(const top::RapSpec& spec, const top::Roster* roster) {
  const Parameters p(director_manifest(), spec.parameters, spec.where, "camera director", spec.id);
  DirectorOptions o;
  o.name = p.string("name", spec.id);
  camera::Camera base = o.camera;
  if (const std::string* id = p.text("camera")) {
    const top::RapSpec* cam = roster ? roster->find_rap(*id) : nullptr;
    if (roster != nullptr && (cam == nullptr || cam->adapter != kCameraAdapter)) {
      p.fail("parameter 'camera' must name a RAP with Adapter=\"" + std::string(kCameraAdapter) +
             "\"; found '" + *id + "'");
    }
    if (cam != nullptr) {
      base = camera_spec(*cam).ranges;
    }
  }
  o.camera = read_ranges(p, base);
  const auto period = checked_seconds(p.number("period", 1.0));
  if (!period || *period <= Duration::zero()) {
    p.fail("parameter 'period' must be at least a microsecond and at most 1e9 seconds");
  }
  o.period = *period;
  o.search.epsilon = p.number("eps", 0.1);
  o.search.algorithm = p.string("algorithm", "bnb") == "lattice"
                           ? camera::Algorithm::exhaustive_lattice
                           : camera::Algorithm::branch_and_bound;
  o.search.threads = static_cast<unsigned>(p.integer("threads", 0));

  if (p.text("watches") != nullptr) {
    o.roles.capabilities = p.words("watches");
  } else {
    for (const auto& [capability, value] : spec.capabilities) {
      if (value > 0) {
        o.roles.capabilities.push_back(capability);
      }
    }
  }
  o.roles.x_field = p.string("x-field", "x");
  o.roles.y_field = p.string("y-field", "y");
  o.roles.z_field = p.string("z-field", "z");
  o.roles.width = p.number("request-width", 40);
  o.roles.height = p.number("request-height", 30);
  o.roles.z = p.number("request-z", o.camera.zmin);
  o.frame_class = p.string("belief", "CameraFrame");
  o.coverage_class = p.string("coverage-belief", "");
  if (const std::string* file = p.text("store")) {
    if (file->empty()) {
      p.fail("parameter 'store' must name a file");
    }
    o.store = std::make_shared<camera::FrameStore>(*file);
  }
  return o;
}

CameraAdapters::CameraAdapters(std::shared_ptr<const top::Roster> roster, DirectorDefaults defaults)
    : roster_(std::move(roster)), defaults_(std::move(defaults)) {
  if (!roster_) {
    throw std::invalid_argument("CameraAdapters needs a roster");
  }
}

std::shared_ptr<SimulatedPtz> CameraAdapters::camera(std::string_view id) {
  if (auto it = cameras_.find(id); it != cameras_.end()) {
    return it->second;
  }
  const top::RapSpec* spec = roster_->find_rap(id);
  if (spec == nullptr || spec->adapter != kCameraAdapter) {
    return nullptr;
  }
  const CameraSpec c = camera_spec(*spec);
  auto cam = std::make_shared<SimulatedPtz>(c.ranges, c.servo, c.start);
  cameras_.emplace(std::string(id), cam);
  return cam;
}

CameraDirector* CameraAdapters::director(std::string_view id) const {
  auto it = directors_.find(id);
  return it == directors_.end() ? nullptr : it->second;
}

std::unique_ptr<RapAdapter> CameraAdapters::make(const top::RapSpec& spec) {
  if (spec.adapter == kCameraAdapter) {
    const CameraSpec c = camera_spec(spec);
    CameraRapOptions o;
    o.camera = camera(spec.id);
    o.state_class = c.state_class;
    o.point_capability = c.point_capability;
    return std::make_unique<CameraRap>(std::move(o));
  }
  if (spec.adapter != kDirectorAdapter) {
    return nullptr;
  }
  DirectorOptions o = director_options(spec, roster_.get());
  if (!o.store) {
    o.store = defaults_.store;
  }
  o.stopwatch = defaults_.stopwatch;
  if (auto it = spec.parameters.find("camera"); it != spec.parameters.end()) {
    o.camera_device = camera(it->second);
  }
  auto director = std::make_unique<CameraDirector>(std::move(o));
  directors_[spec.id] = director.get();
  return director;
}

}  // namespace rapteam::camera_adapter

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/core/diagnostic.hpp>

namespace rapteam::camera_adapter {

namespace {

// One RAP's parameters, checked against the names its adapter knows, with errors that say where.
class Parameters {
 public:
  Parameters(const top::RapSpec& spec, std::string what, std::vector<std::string> known)
      : spec_(spec), what_(std::move(what)) {
    for (const auto& [name, value] : spec.parameters) {
      if (std::find(known.begin(), known.end(), name) != known.end()) {
        continue;
      }
      std::string message = "unknown parameter '" + name + "'";
      if (auto near = rapteam::did_you_mean(name, known)) {
        message += "; did you mean '" + *near + "'?";
      } else {
        std::string all;
        for (const auto& k : known) {
          all += (all.empty() ? "" : ", ") + k;
        }
        message += "; a " + what_ + " knows " + all;
      }
      fail(message);
    }
  }

  [[nodiscard]] const std::string* text(std::string_view name) const {
    auto it = spec_.parameters.find(name);
    return it == spec_.parameters.end() ? nullptr : &it->second;
  }

  [[nodiscard]] std::string string(std::string_view name, std::string fallback,
                                   bool may_be_empty = false) const {
    const std::string* value = text(name);
    if (value != nullptr && value->empty() && !may_be_empty) {
      fail("parameter '" + std::string(name) + "' must not be empty");
    }
    return value ? *value : fallback;
  }

  /// A finite number, > low (or >= low when closed), <= high.
  [[nodiscard]] double number(std::string_view name, double fallback, double low, double high,
                              bool closed_low, const char* what) const {
    const std::string* value = text(name);
    if (value == nullptr) {
      return fallback;
    }
    double out = 0.0;
    const char* end = value->data() + value->size();
    auto [ptr, ec] = std::from_chars(value->data(), end, out);
    const bool ok = !value->empty() && ec == std::errc() && ptr == end && std::isfinite(out) &&
                    (closed_low ? out >= low : out > low) && out <= high;
    if (!ok) {
      fail("parameter '" + std::string(name) + "' must be " + what + "; found '" + *value + "'");
    }
    return out;
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw std::invalid_argument(spec_.where.str() + ": " + what_ + " '" + spec_.id +
                                "': " + message);
  }

 private:
  const top::RapSpec& spec_;
  std::string what_;
};

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  for (char c : text + " ") {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!word.empty()) {
        out.push_back(word);
      }
      word.clear();
    } else {
      word += c;
    }
  }
  return out;
}

constexpr double kBig = 1e12;  // well inside what rapteam::camera accepts as a coordinate

camera::Camera read_ranges(const Parameters& p, camera::Camera c) {
  c.w = p.number("w", c.w, 0, kBig, true, "a number from 0 to 10^12");
  c.h = p.number("h", c.h, 0, kBig, true, "a number from 0 to 10^12");
  c.zmin = p.number("zmin", c.zmin, 0, kBig, false, "a positive number");
  c.zmax = p.number("zmax", c.zmax, 0, kBig, false, "a positive number");
  c.kx = p.number("kx", c.kx, 0, kBig, false, "a positive number");
  c.ky = p.number("ky", c.ky, 0, kBig, false, "a positive number");
  if (auto why = camera::check_camera(c)) {
    p.fail(*why);
  }
  return c;
}

const std::vector<std::string>& camera_parameters() {
  static const std::vector<std::string> names = {"w",     "h", "zmin", "zmax", "kx",     "ky",
                                                 "servo", "x", "y",    "z",    "belief", "points"};
  return names;
}

const std::vector<std::string>& director_parameters() {
  static const std::vector<std::string> names = {
      "name",           "period",    "eps",     "algorithm",
      "threads",        "w",         "h",       "zmin",
      "zmax",           "kx",        "ky",      "watches",
      "x-field",        "y-field",   "z-field", "request-width",
      "request-height", "request-z", "belief",  "coverage-belief",
      "store",          "camera"};
  return names;
}

}  // namespace

CameraSpec camera_spec(const top::RapSpec& spec) {
  const Parameters p(spec, "camera RAP", camera_parameters());
  CameraSpec c;
  c.ranges = read_ranges(p, c.ranges);
  c.servo = seconds(p.number("servo", 1.0, 0, 1e6, true, "a number of seconds from 0"));
  if (p.text("x") || p.text("y") || p.text("z")) {
    c.start = camera::Frame{p.number("x", c.ranges.w / 2, -kBig, kBig, true, "a number"),
                            p.number("y", c.ranges.h / 2, -kBig, kBig, true, "a number"),
                            p.number("z", c.ranges.zmax, 0, kBig, false, "a positive number")};
  }
  c.state_class = p.string("belief", c.state_class);
  c.point_capability = p.string("points", c.point_capability);
  return c;
}

DirectorOptions director_options(const top::RapSpec& spec, const top::Roster* roster) {
  const Parameters p(spec, "camera director", director_parameters());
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
  o.period = seconds(p.number("period", 1.0, 0, 1e6, false, "a positive number of seconds"));
  if (o.period <= Duration::zero()) {
    p.fail("parameter 'period' must be at least a microsecond");
  }
  o.search.epsilon = p.number("eps", 0.1, 0, 1, false, "a number between 0 and 1");
  if (o.search.epsilon >= 1) {
    p.fail("parameter 'eps' must be a number between 0 and 1; found '" + *p.text("eps") + "'");
  }
  const std::string algorithm = p.string("algorithm", "bnb");
  if (algorithm == "bnb") {
    o.search.algorithm = camera::Algorithm::branch_and_bound;
  } else if (algorithm == "lattice") {
    o.search.algorithm = camera::Algorithm::exhaustive_lattice;
  } else {
    p.fail("parameter 'algorithm' must be 'bnb' (Algorithm 2) or 'lattice' (Algorithm 1); found '" +
           algorithm + "'");
  }
  const double threads = p.number("threads", 0, 0, 256, true, "a whole number from 0 to 256");
  if (threads != std::floor(threads)) {
    p.fail("parameter 'threads' must be a whole number from 0 to 256");
  }
  o.search.threads = static_cast<unsigned>(threads);

  if (const std::string* text = p.text("watches")) {
    o.roles.capabilities = words(*text);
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
  o.roles.width = p.number("request-width", 40, 0, kBig, false, "a positive number");
  o.roles.height = p.number("request-height", 30, 0, kBig, false, "a positive number");
  o.roles.z = p.number("request-z", o.camera.zmin, 0, kBig, false, "a positive number");
  o.frame_class = p.string("belief", "CameraFrame");
  o.coverage_class = p.string("coverage-belief", "", true);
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

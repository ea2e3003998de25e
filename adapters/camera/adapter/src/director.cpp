#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <rapteam/camera_adapter/binding_fields.hpp>
#include <rapteam/camera_adapter/director.hpp>

namespace rapteam::camera_adapter {

namespace {

bool positive(double v) {
  return std::isfinite(v) && v > 0;
}

const DirectorOptions& checked(const DirectorOptions& o) {
  const std::string who = "camera director '" + o.name + "': ";
  if (o.name.empty()) {
    throw std::invalid_argument("a camera director needs a name");
  }
  if (auto why = camera::check_camera(o.camera)) {
    throw std::invalid_argument(who + *why);
  }
  if (!(o.search.epsilon > 0 && o.search.epsilon < 1)) {
    throw std::invalid_argument(who + "epsilon must be between 0 and 1");
  }
  if (o.period <= Duration::zero()) {
    throw std::invalid_argument(who + "the period must be positive");
  }
  if (!positive(o.roles.width) || !positive(o.roles.height) || !positive(o.roles.z)) {
    throw std::invalid_argument(who + "a role's request needs a positive width, height and z");
  }
  try {
    (void)camera::Lattice::for_bound(o.camera, o.search.epsilon, o.search.limits);
  } catch (const std::exception& e) {
    throw std::invalid_argument(who + e.what());  // an epsilon too fine for the lattice limits
  }
  if (o.frame_class.empty()) {
    throw std::invalid_argument(who + "the frame belief needs a class");
  }
  if (o.camera_device) {
    const camera::Camera& a = o.camera;
    const camera::Camera& b = o.camera_device->ranges();
    if (a.w != b.w || a.h != b.h || a.zmin != b.zmin || a.zmax != b.zmax || a.kx != b.kx ||
        a.ky != b.ky) {
      throw std::invalid_argument(who + "the camera it commands has other ranges than its own");
    }
  }
  return o;
}

}  // namespace

CameraDirector::CameraDirector(DirectorOptions options)
    : options_(std::move(options)), selector_(checked(options_).search) {
  if (options_.store) {
    session_ = options_.store->begin_session(options_.name, options_.camera, options_.search);
  }
}

CameraDirector::~CameraDirector() {
  lifetime_.end();  // the period timer must not run; no executor call (it may be gone)
}

void CameraDirector::attach(RapContext& context) {
  context_ = &context;
  if (options_.camera_device) {
    options_.camera_device->attach(context.executor());
  }
  timer_ = context.executor().schedule_after(
      options_.period, lifetime_.guard([](CameraDirector& self) { self.tick(); }));
}

void CameraDirector::tick() {
  run_period();
  timer_ = context_->executor().schedule_after(
      options_.period, lifetime_.guard([](CameraDirector& self) { self.tick(); }));
}

std::optional<camera::Request> CameraDirector::request_for(const RoleInfo& role) const {
  const RoleRequests& r = options_.roles;
  if (std::find(r.capabilities.begin(), r.capabilities.end(), role.capability) ==
      r.capabilities.end()) {
    return std::nullopt;
  }
  const auto x = number_field(role.binding, r.x_field);
  const auto y = number_field(role.binding, r.y_field);
  if (!x || !y) {
    return std::nullopt;
  }
  double z = number_field(role.binding, r.z_field).value_or(r.z);
  if (!positive(z)) {
    z = r.z;
  }
  const camera::Box box{*x - r.width / 2, *y - r.height / 2, *x + r.width / 2, *y + r.height / 2};
  if (!(std::isfinite(box.xmin) && std::isfinite(box.xmax) && std::isfinite(box.ymin) &&
        std::isfinite(box.ymax))) {
    return std::nullopt;
  }
  try {
    return camera::Request{camera::Polygon::rectangle(box), z};
  } catch (const std::exception&) {
    return std::nullopt;  // beyond the coordinates a polygon accepts
  }
}

void CameraDirector::offer(OfferId offer, const RoleInfo& role) {
  if (context_ == nullptr) {
    return;
  }
  context_->answer(offer, role.kind == RoleKind::Domain && request_for(role).has_value());
}

void CameraDirector::assigned(const RoleInfo& role) {
  if (context_ == nullptr || role.kind != RoleKind::Domain) {
    return;  // allocation and meta-reasoning roles are not the director's to answer
  }
  for (const auto& [id, active] : requests_) {
    if (active.role && *active.role == role.role) {
      return;  // told twice: it is a request already
    }
  }
  auto request = request_for(role);
  if (!request) {
    context_->give_up(
        role.role, "camera director '" + options_.name + "' watches roles bound to numeric " +
                       options_.roles.x_field + " and " + options_.roles.y_field +
                       " (capabilities: " +
                       [&] {
                         std::string out;
                         for (const auto& c : options_.roles.capabilities) {
                           out += (out.empty() ? "" : ", ") + c;
                         }
                         return out.empty() ? std::string("none") : out;
                       }() +
                       "), not '" + role.capability + "'");
    return;
  }
  add(ActiveRequest{.source = camera::RequestSource::team_belief,
                    .who = role.role.str(),
                    .request = std::move(*request),
                    .role = role.role});
}

void CameraDirector::revoked(const RoleInfo& role, RevokeReason /*reason*/) {
  for (auto it = requests_.begin(); it != requests_.end(); ++it) {
    if (it->second.role && *it->second.role == role.role) {
      remove(it);
      if (!options_.coverage_class.empty() && context_ != nullptr) {
        // Not watched any more: say so rather than leave the last period's answer standing.
        Belief coverage(options_.coverage_class, role.role.str());
        coverage.set("satisfaction", 0.0).set("in-view", false).set("period", next_period_ - 1);
        context_->observe(std::move(coverage));
      }
      return;
    }
  }
}

void CameraDirector::store(const std::function<void()>& write) {
  try {
    write();
  } catch (const camera::StoreError& e) {
    // The camera must keep working when the disk does not: the frame is chosen and posted all
    // the same, and the failure is counted for whoever watches the director.
    ++store_failures_;
    last_store_error_ = e.what();
  }
}

RequestId CameraDirector::submit(FrameRequest request) {
  if (!positive(request.request.z)) {
    throw std::invalid_argument("a frame request needs a positive, finite frame size z");
  }
  if (request.lifetime && *request.lifetime <= Duration::zero()) {
    throw std::invalid_argument("a frame request's lifetime must be positive");
  }
  if (request.source == camera::RequestSource::team_belief) {
    throw std::invalid_argument("requests from team beliefs come through roles, not submit()");
  }
  if (context_ == nullptr) {
    throw std::logic_error("camera director '" + options_.name + "' is not attached yet");
  }
  std::optional<TimePoint> expires;
  if (request.lifetime) {
    expires = context_->now() + *request.lifetime;
  }
  return add(ActiveRequest{.source = request.source,
                           .who = std::move(request.who),
                           .request = std::move(request.request),
                           .expires = expires});
}

bool CameraDirector::cancel(RequestId id) {
  auto it = requests_.find(id);
  if (it == requests_.end()) {
    return false;
  }
  remove(it);
  return true;
}

RequestId CameraDirector::add(ActiveRequest request) {
  request.id = next_id_++;
  request.since_period = next_period_;
  if (options_.store) {
    const camera::TimedRequest row{request.id, request.source, request.since_period, 0,
                                   request.request};
    store([&] { options_.store->add_requests(session_, std::span(&row, 1), true); });
  }
  const RequestId id = request.id;
  requests_.emplace(id, std::move(request));
  return id;
}

void CameraDirector::remove(std::map<RequestId, ActiveRequest>::iterator it) {
  if (options_.store) {
    // Gone from the next period on: that is the first period it takes no part in.
    store([&] { options_.store->set_departure(session_, it->first, next_period_); });
  }
  requests_.erase(it);
}

const PeriodReport& CameraDirector::run_period() {
  if (context_ == nullptr) {
    throw std::logic_error("camera director '" + options_.name + "' is not attached yet");
  }
  const TimePoint now = context_->now();
  for (auto it = requests_.begin(); it != requests_.end();) {
    auto next = std::next(it);
    if (it->second.expires && *it->second.expires <= now) {
      remove(it);
    }
    it = next;
  }
  PeriodReport report;
  report.period = next_period_++;
  report.at = now;
  camera::Problem problem{options_.camera, {}};
  problem.requests.reserve(requests_.size());
  report.requests.reserve(requests_.size());
  for (const auto& [id, active] : requests_) {
    problem.requests.push_back(active.request);
    report.requests.push_back(active);
  }
  selector_.set_hint(last_ ? std::optional<camera::Frame>(last_->result.frame) : std::nullopt);
  const Duration t0 = options_.stopwatch ? options_.stopwatch() : Duration::zero();
  report.result = selector_.select(problem);
  report.elapsed = (options_.stopwatch ? options_.stopwatch() : Duration::zero()) - t0;
  report.request_satisfaction.reserve(problem.requests.size());
  for (const camera::Request& r : problem.requests) {
    report.request_satisfaction.push_back(
        camera::request_satisfaction(options_.camera, r, report.result.frame));
  }
  if (options_.camera_device) {
    options_.camera_device->move_to(report.result.frame);
  }
  if (options_.store) {
    camera::PeriodFrame row;
    row.period = report.period;
    row.frame = report.result.frame;
    row.satisfaction = report.result.satisfaction;
    row.evaluated = report.result.evaluated;
    row.lattice_points = report.result.lattice_points;
    row.elapsed_us = static_cast<std::uint64_t>(std::max<Duration::rep>(report.elapsed.count(), 0));
    row.active_requests = report.requests.size();
    store([&] { options_.store->add_frame(session_, row); });
  }
  last_ = std::move(report);
  post(*last_);
  for (DirectorListener* listener : std::vector<DirectorListener*>(listeners_)) {
    listener->period_done(*this, *last_);
  }
  return *last_;
}

void CameraDirector::post(const PeriodReport& report) {
  const camera::Frame& f = report.result.frame;
  Belief frame(options_.frame_class, context_->rap());
  frame.set("x", f.x).set("y", f.y).set("z", f.z);
  frame.set("satisfaction", report.result.satisfaction);
  frame.set("requests", report.requests.size());
  frame.set("period", report.period);
  frame.set("evaluated", report.result.evaluated);
  context_->observe(std::move(frame));
  if (options_.coverage_class.empty()) {
    return;
  }
  for (std::size_t i = 0; i < report.requests.size(); ++i) {
    const ActiveRequest& r = report.requests[i];
    if (!r.role) {
      continue;
    }
    const double s = report.request_satisfaction[i];
    Belief coverage(options_.coverage_class, r.role->str());
    coverage.set("satisfaction", s).set("in-view", s > 0).set("period", report.period);
    context_->observe(std::move(coverage));
  }
}

void CameraDirector::listen(DirectorListener& listener) {
  if (std::find(listeners_.begin(), listeners_.end(), &listener) == listeners_.end()) {
    listeners_.push_back(&listener);
  }
}

void CameraDirector::unlisten(DirectorListener& listener) {
  std::erase(listeners_, &listener);
}

}  // namespace rapteam::camera_adapter

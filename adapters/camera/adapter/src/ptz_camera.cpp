#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <rapteam/camera_adapter/ptz_camera.hpp>

namespace rapteam::camera_adapter {

camera::Frame clamp_to_ranges(const camera::Camera& ranges, camera::Frame frame) {
  frame.x = std::clamp(frame.x, 0.0, ranges.w);
  frame.y = std::clamp(frame.y, 0.0, ranges.h);
  frame.z = std::clamp(frame.z, ranges.zmin, ranges.zmax);
  return frame;
}

namespace {

const camera::Camera& checked(const camera::Camera& ranges, Duration servo_time) {
  if (auto why = camera::check_camera(ranges)) {
    throw std::invalid_argument("simulated camera: " + *why);
  }
  if (servo_time < Duration::zero()) {
    throw std::invalid_argument("simulated camera: the servo time must not be negative");
  }
  return ranges;
}

}  // namespace

SimulatedPtz::SimulatedPtz(camera::Camera ranges, Duration servo_time,
                           std::optional<camera::Frame> start)
    : ranges_(checked(ranges, servo_time)),
      servo_time_(servo_time),
      frame_(clamp_to_ranges(
          ranges_, start.value_or(camera::Frame{ranges.w / 2, ranges.h / 2, ranges.zmax}))),
      target_(frame_) {}

SimulatedPtz::~SimulatedPtz() {
  lifetime_.end();  // no executor call: it may be gone; the pending arrival does nothing
}

void SimulatedPtz::attach(Executor& executor) {
  if (executor_ != nullptr && executor_ != &executor) {
    throw std::logic_error("simulated camera: attached to another executor already");
  }
  executor_ = &executor;
}

void SimulatedPtz::move_to(camera::Frame target) {
  if (executor_ == nullptr) {
    throw std::logic_error("simulated camera: move_to before attach");
  }
  target = clamp_to_ranges(ranges_, target);
  if (moving_ ? target == target_ : target == frame_) {
    return;
  }
  if (moving_) {
    executor_->cancel(timer_);
  }
  moving_ = true;
  target_ = target;
  ++moves_;
  timer_ = executor_->schedule_after(servo_time_,
                                     lifetime_.guard([](SimulatedPtz& self) { self.arrive(); }));
  notify(PtzEvent{PtzEvent::Kind::moving, target_});
}

std::optional<camera::Frame> SimulatedPtz::target() const {
  return moving_ ? std::optional<camera::Frame>(target_) : std::nullopt;
}

void SimulatedPtz::arrive() {
  moving_ = false;
  frame_ = target_;
  notify(PtzEvent{PtzEvent::Kind::arrived, frame_});
}

PtzCamera::ObserverId SimulatedPtz::observe(Observer observer) {
  const ObserverId id = next_observer_++;
  observers_.emplace(id, std::move(observer));
  return id;
}

void SimulatedPtz::unobserve(ObserverId id) {
  observers_.erase(id);
}

void SimulatedPtz::notify(const PtzEvent& event) {
  // A copy: an observer may unobserve (itself or another) while being told.
  std::vector<std::pair<ObserverId, Observer>> now(observers_.begin(), observers_.end());
  for (const auto& [id, observer] : now) {
    if (observers_.count(id) != 0) {
      observer(event);
    }
  }
}

}  // namespace rapteam::camera_adapter

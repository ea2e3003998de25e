// A pan-tilt-zoom camera as the team drives it: where it points, and a command to point it
// elsewhere. A real camera's driver implements PtzCamera (its network protocol behind move_to);
// SimulatedPtz is one on an executor's clock that takes a fixed servo time per move.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include <rapteam/camera/problem.hpp>
#include <rapteam/core/lifetime.hpp>
#include <rapteam/interfaces/executor.hpp>

namespace rapteam::camera_adapter {

/// What a camera reports: it started a move towards `frame`, or it is at rest at `frame`.
struct PtzEvent {
  enum class Kind { moving, arrived };
  Kind kind = Kind::arrived;
  camera::Frame frame;
};

/// A pan-tilt-zoom camera. Events are delivered on the executor it was attached to (the team's),
/// one at a time; an observer must not destroy the camera from inside a callback.
class PtzCamera {
 public:
  using ObserverId = std::uint64_t;
  using Observer = std::function<void(const PtzEvent&)>;

  virtual ~PtzCamera() = default;

  /// The executor its events are delivered on and its moves are timed by; called by the camera
  /// RAP's and the director's attach (again with the same executor: no effect). move_to() before
  /// attach throws std::logic_error.
  virtual void attach(Executor& executor) = 0;

  /// The pan, tilt and zoom ranges and the aspect ratio.
  [[nodiscard]] virtual const camera::Camera& ranges() const = 0;
  /// Where it is at rest, or the frame it last rested at while it moves.
  [[nodiscard]] virtual camera::Frame frame() const = 0;
  [[nodiscard]] virtual bool moving() const = 0;
  /// Starts a move to `target`, clamped into ranges(); replaces a move under way. A target equal
  /// to the frame it rests at (and no move under way) does nothing.
  virtual void move_to(camera::Frame target) = 0;

  /// `observer` hears every event from now on, until unobserve(id).
  virtual ObserverId observe(Observer observer) = 0;
  virtual void unobserve(ObserverId id) = 0;
};

/// `frame` moved into the camera's ranges (centre into [0, w] x [0, h], size into [zmin, zmax]).
[[nodiscard]] camera::Frame clamp_to_ranges(const camera::Camera& ranges, camera::Frame frame);

/// A simulated camera: every move takes `servo_time` (seed 002, V-B: "camera servo time is
/// around 1 s"), after which it rests at the target and says so. Counts its moves.
class SimulatedPtz final : public PtzCamera {
 public:
  /// Throws std::invalid_argument for unusable ranges or a negative servo time. Starts at rest
  /// at `start` (clamped), by default the widest frame at the centre.
  SimulatedPtz(camera::Camera ranges, Duration servo_time,
               std::optional<camera::Frame> start = std::nullopt);
  ~SimulatedPtz() override;
  SimulatedPtz(const SimulatedPtz&) = delete;
  SimulatedPtz& operator=(const SimulatedPtz&) = delete;

  /// Throws std::logic_error when attached to another executor already.
  void attach(Executor& executor) override;
  [[nodiscard]] const camera::Camera& ranges() const override { return ranges_; }
  [[nodiscard]] camera::Frame frame() const override { return frame_; }
  [[nodiscard]] bool moving() const override { return moving_; }
  void move_to(camera::Frame target) override;
  ObserverId observe(Observer observer) override;
  void unobserve(ObserverId id) override;

  [[nodiscard]] Duration servo_time() const { return servo_time_; }
  /// Moves started so far (a replaced move counts).
  [[nodiscard]] std::uint64_t moves() const { return moves_; }
  /// The target of the move under way, if any.
  [[nodiscard]] std::optional<camera::Frame> target() const;

 private:
  void arrive();
  void notify(const PtzEvent& event);

  Executor* executor_ = nullptr;
  camera::Camera ranges_;
  Duration servo_time_;
  camera::Frame frame_;
  camera::Frame target_;
  bool moving_ = false;
  Executor::TimerId timer_ = 0;
  std::uint64_t moves_ = 0;
  ObserverId next_observer_ = 1;
  std::map<ObserverId, Observer> observers_;
  Lifetime<SimulatedPtz> lifetime_{*this};  // a destroyed camera's arrival does nothing
};

}  // namespace rapteam::camera_adapter

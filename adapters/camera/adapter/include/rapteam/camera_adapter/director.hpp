// The camera director: a RAP that fills the frame-selection coordination role (seed 002). It
// gathers frame requests from people and sensors (submit) and from the team (roles whose plan is
// bound to a belief's x and y, such as one "Watch Fire" plan per fire), and every period picks
// the frame that satisfies them best (Algorithm 2 of rapteam::camera), commands the camera, and
// posts the frame as a belief plans can match. Requests and frames go to a SQLite FrameStore
// when it is given one.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/frame_store.hpp>
#include <rapteam/camera/workload.hpp>
#include <rapteam/camera_adapter/ptz_camera.hpp>
#include <rapteam/core/lifetime.hpp>
#include <rapteam/interfaces/rap_adapter.hpp>

namespace rapteam::camera_adapter {

/// How a role (a team belief, through the plan bound to it) becomes a request: the rectangle of
/// `width` x `height` centred on the binding's (x_field, y_field), wanting frame size z_field
/// (or `z` when the binding has none).
struct RoleRequests {
  std::vector<std::string> capabilities;  ///< roles it watches, e.g. "WatchFire"
  std::string x_field = "x";
  std::string y_field = "y";
  std::string z_field = "z";
  double width = 40;   ///< in panorama units
  double height = 30;  ///< in panorama units
  double z = 40;       ///< wanted frame size when the binding names none
};

struct DirectorOptions {
  /// The session label in the store; must not be empty.
  std::string name = "director";
  /// Pan, tilt and zoom ranges and aspect ratio (seed 002, section V: 500 x 500, z in [40, 80]).
  camera::Camera camera{500, 500, 40, 80, 4, 3};
  /// Epsilon, algorithm and threads of the search (default Algorithm 2, epsilon 0.1 as in the
  /// seed's field deployments). The previous period's frame is always the search's hint.
  camera::SearchOptions search;
  /// One frame per period (seed 002, V-B: the camera's servo time is about 1 s).
  Duration period = std::chrono::seconds(1);
  RoleRequests roles;
  /// The belief each period's frame is posted as: class `frame_class`, id the RAP's id, fields
  /// x, y, z, satisfaction, requests, period, evaluated.
  std::string frame_class = "CameraFrame";
  /// When not empty, each role's request also gets a belief of this class (id: the role, as
  /// RoleRef::str()) with the satisfaction the period's frame gives it and whether it is in view
  /// (satisfaction > 0), so that a plan can tell whether the camera sees its fire.
  std::string coverage_class;
  /// The camera it commands each period; null: it only posts the frame beliefs.
  std::shared_ptr<PtzCamera> camera_device;
  /// Null: nothing persists. Otherwise one session per director, with every request and frame.
  std::shared_ptr<camera::FrameStore> store;
  /// Measures a search for PeriodFrame::elapsed_us (the library reads no clock); null: 0.
  std::function<Duration()> stopwatch;
};

using RequestId = std::uint64_t;

/// A request from a person or a sensor.
struct FrameRequest {
  camera::RequestSource source = camera::RequestSource::person;
  std::string who;  ///< a user name or a sensor id, for the front end
  camera::Request request;
  /// How long it stays; none: until cancel(). A motion sensor's request typically lapses.
  std::optional<Duration> lifetime;
};

/// A request the director is serving.
struct ActiveRequest {
  RequestId id = 0;
  camera::RequestSource source = camera::RequestSource::person;
  std::string who;
  camera::Request request;
  std::optional<TimePoint> expires;
  std::optional<RoleRef> role;  ///< for requests from roles
  std::uint64_t since_period = 0;
};

/// One period's outcome.
struct PeriodReport {
  std::uint64_t period = 0;  ///< 1, 2, ...
  TimePoint at{};
  camera::SearchResult result;
  std::vector<ActiveRequest> requests;       ///< the requests it served, in id order
  std::vector<double> request_satisfaction;  ///< s_i of each, in the same order
  Duration elapsed{};                        ///< from the stopwatch, if any
};

class CameraDirector;

/// What a front end hears: called on the proxy's executor after each period.
class DirectorListener {
 public:
  virtual ~DirectorListener() = default;
  virtual void period_done(CameraDirector& director, const PeriodReport& report) = 0;
};

/// The adapter. Periods start one period after attach() and repeat every period. A period with no
/// requests still posts a frame (the widest, at the centre) so that the belief always says where
/// the camera is told to be. Everything runs on the proxy's executor;
/// submit() and cancel() must be called there too. Do not destroy it while its executor may
/// still run its tasks other than with its proxy's team. A store write that fails does not stop
/// it: see store_failures().
class CameraDirector final : public RapAdapter {
 public:
  /// Throws std::invalid_argument for unusable options (an empty name or frame class, a bad
  /// camera, epsilon outside (0, 1) or too fine for search.limits, a period that is not positive, a
  /// role-request size or z that is not positive, a camera device whose ranges differ) and
  /// camera::StoreError for a store that cannot be written.
  explicit CameraDirector(DirectorOptions options);
  ~CameraDirector() override;
  CameraDirector(const CameraDirector&) = delete;
  CameraDirector& operator=(const CameraDirector&) = delete;

  // RapAdapter ------------------------------------------------------------------------------
  void attach(RapContext& context) override;
  /// Accepts domain roles it watches whose binding has numeric x and y fields.
  void offer(OfferId offer, const RoleInfo& role) override;
  /// A watched role becomes a request (held until revoked); any other role is given up.
  void assigned(const RoleInfo& role) override;
  void revoked(const RoleInfo& role, RevokeReason reason) override;

  // Front end -------------------------------------------------------------------------------
  /// Adds a request, served from the next period on. Throws std::invalid_argument for a wanted
  /// frame size that is not a positive finite number or a lifetime that is not positive.
  RequestId submit(FrameRequest request);
  /// Removes a request; false if there was none (never given, cancelled, or lapsed).
  bool cancel(RequestId id);
  /// Runs a period now (the timer keeps its rhythm). For front ends that want an answer at once.
  const PeriodReport& run_period();

  void listen(DirectorListener& listener);
  void unlisten(DirectorListener& listener);

  [[nodiscard]] const std::map<RequestId, ActiveRequest>& requests() const { return requests_; }
  /// The latest period's report, if a period ran.
  [[nodiscard]] const PeriodReport* last() const { return last_ ? &*last_ : nullptr; }
  [[nodiscard]] const DirectorOptions& options() const { return options_; }
  /// The store session, or 0 without a store.
  [[nodiscard]] std::int64_t session() const { return session_; }
  /// Writes to the store that failed (the director goes on without them), and the last message.
  [[nodiscard]] std::uint64_t store_failures() const { return store_failures_; }
  [[nodiscard]] const std::string& last_store_error() const { return last_store_error_; }

 private:
  RequestId add(ActiveRequest request);
  void remove(std::map<RequestId, ActiveRequest>::iterator it);
  void tick();
  void post(const PeriodReport& report);
  std::optional<camera::Request> request_for(const RoleInfo& role) const;
  void store(const std::function<void()>& write);

  DirectorOptions options_;
  camera::FrameSelector selector_;
  RapContext* context_ = nullptr;
  std::int64_t session_ = 0;
  std::map<RequestId, ActiveRequest> requests_;
  RequestId next_id_ = 1;
  std::uint64_t next_period_ = 1;
  Executor::TimerId timer_ = 0;
  std::optional<PeriodReport> last_;
  std::vector<DirectorListener*> listeners_;
  std::uint64_t store_failures_ = 0;
  std::string last_store_error_;
  Lifetime<CameraDirector> lifetime_{*this};  // the period timer runs only while it lasts
};

}  // namespace rapteam::camera_adapter

// The camera director and the simulated camera, call by call against a recording context on a
// simulated clock: requests from people, sensors and roles, one frame per period posted as a
// belief, the camera commanded and reporting where it is, requests and frames in SQLite.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <rapteam/camera_adapter/camera_rap.hpp>
#include <rapteam/camera_adapter/director.hpp>
#include <rapteam/testing/recording_context.hpp>

#include "camera_roles.hpp"

namespace {

using namespace rapteam;
using namespace rapteam::camera_adapter;
using camera_test::real;
using camera_test::role_with;
using rapteam::testing::RecordingContext;

// Seed 002's camera (500 x 500, z in [40, 80], 4:3); a 4:3 rectangle of frame size z around (x, y).
camera::Request frame_sized(double x, double y, double z, double want) {
  return camera::Request{
      camera::Polygon::rectangle({x - 2 * z, y - 1.5 * z, x + 2 * z, y + 1.5 * z}), want};
}

FrameRequest from_person(camera::Request r) {
  return FrameRequest{camera::RequestSource::person, "ann", std::move(r), std::nullopt};
}

DirectorOptions watching_fires() {
  DirectorOptions o;
  o.roles.capabilities = {"WatchFire"};
  return o;
}

TEST(CameraDirector, FramesTheOnlyRequestEveryPeriodAndPostsIt) {
  RecordingContext context{"director"};
  CameraDirector director(DirectorOptions{});
  director.attach(context);
  director.submit(from_person(frame_sized(100, 120, 40, 40)));
  context.clock().run_for(seconds(0.5));
  EXPECT_TRUE(context.of("CameraFrame").empty()) << "the first period is one period in";
  context.clock().run_for(seconds(2.6));
  const auto frames = context.of("CameraFrame");
  ASSERT_EQ(frames.size(), 3u);
  const Belief& f = frames.back();
  EXPECT_EQ(f.id(), "director");
  EXPECT_NEAR(real(f, "x"), 100, 8);
  EXPECT_NEAR(real(f, "y"), 120, 8);
  EXPECT_NEAR(real(f, "z"), 40, 4);
  EXPECT_GE(real(f, "satisfaction"), 1 - 0.1) << "Theorem 1 with the default epsilon";
  EXPECT_EQ(*f.get("period"), Value(std::int64_t{3}));
  EXPECT_EQ(*f.get("requests"), Value(std::int64_t{1}));
  ASSERT_NE(director.last(), nullptr);
  EXPECT_EQ(director.last()->requests.size(), 1u);
  EXPECT_NEAR(director.last()->request_satisfaction[0], real(f, "satisfaction"), 1e-12);
}

TEST(CameraDirector, ASensorsRequestLapsesAndACancelledOneGoes) {
  RecordingContext context{"director"};
  CameraDirector director(DirectorOptions{});
  director.attach(context);
  const RequestId sensor = director.submit(FrameRequest{
      camera::RequestSource::motion_sensor, "pir-3", frame_sized(400, 80, 40, 40), seconds(2.5)});
  const RequestId person = director.submit(from_person(frame_sized(100, 400, 40, 40)));
  EXPECT_NE(sensor, person);
  context.clock().run_for(seconds(1));
  EXPECT_EQ(director.last()->requests.size(), 2u);
  context.clock().run_for(seconds(2));
  EXPECT_EQ(director.requests().count(sensor), 0u) << "lapsed after 2.5 s";
  EXPECT_EQ(director.last()->requests.size(), 1u);
  EXPECT_NEAR(director.last()->result.frame.x, 100, 8);
  EXPECT_TRUE(director.cancel(person));
  EXPECT_FALSE(director.cancel(person));
  context.clock().run_for(seconds(1));
  EXPECT_EQ(director.last()->requests.size(), 0u);
  EXPECT_EQ(director.last()->result.frame, (camera::Frame{250, 250, 80}))
      << "nobody asks: the widest frame at the centre";
}

TEST(CameraDirector, RefusesUnusableRequestsAndOptions) {
  RecordingContext context{"director"};
  CameraDirector director(DirectorOptions{});
  EXPECT_THROW(director.submit(from_person(frame_sized(100, 100, 40, 40))), std::logic_error)
      << "not attached";
  director.attach(context);
  EXPECT_THROW(director.submit(from_person(frame_sized(100, 100, 40, 0))), std::invalid_argument);
  EXPECT_THROW(director.submit(from_person(frame_sized(100, 100, 40, NAN))), std::invalid_argument);
  EXPECT_THROW(director.submit(FrameRequest{camera::RequestSource::motion_sensor, "s",
                                            frame_sized(100, 100, 40, 40), seconds(0)}),
               std::invalid_argument);
  DirectorOptions bad;
  bad.search.epsilon = 1;
  EXPECT_THROW(CameraDirector{bad}, std::invalid_argument);
  bad = DirectorOptions{};
  bad.search.epsilon = 1e-4;
  EXPECT_THROW(CameraDirector{bad}, std::invalid_argument) << "a lattice beyond the limits";
  bad = DirectorOptions{};
  bad.period = Duration::zero();
  EXPECT_THROW(CameraDirector{bad}, std::invalid_argument);
  bad = DirectorOptions{};
  bad.camera.zmin = 0;
  EXPECT_THROW(CameraDirector{bad}, std::invalid_argument);
  bad = DirectorOptions{};
  bad.camera_device =
      std::make_shared<SimulatedPtz>(camera::Camera{100, 100, 10, 20, 4, 3}, seconds(1));
  EXPECT_THROW(CameraDirector{bad}, std::invalid_argument) << "a camera with other ranges";
}

TEST(CameraDirector, AWatchedRoleBoundToAPlaceIsARequestUntilRevoked) {
  RecordingContext context{"director"};
  DirectorOptions o = watching_fires();
  o.coverage_class = "FireInView";
  CameraDirector director(o);
  director.attach(context);
  const RoleInfo fire =
      role_with("WatchFire", {Field{"location", Value(std::string("b3"))}, Field{"x", Value(300.0)},
                              Field{"y", Value(std::int64_t{200})}});
  const RoleInfo unplaced = role_with("WatchFire", {Field{"location", Value(std::string("b4"))}});
  const RoleInfo other = role_with("FightFire", {Field{"x", Value(1.0)}, Field{"y", Value(1.0)}});
  director.offer(1, fire);
  director.offer(2, unplaced);
  director.offer(3, other);
  ASSERT_EQ(context.answers.size(), 3u);
  EXPECT_TRUE(context.answers[0].second);
  EXPECT_FALSE(context.answers[1].second) << "no x and y: nothing to look at";
  EXPECT_FALSE(context.answers[2].second) << "not a role it watches";

  director.assigned(fire);
  director.assigned(fire);  // told twice: one request
  director.assigned(other);
  ASSERT_EQ(context.gave_up.size(), 1u);
  EXPECT_EQ(context.gave_up[0].role, other.role);
  EXPECT_NE(context.gave_up[0].reason.find("FightFire"), std::string::npos);
  ASSERT_EQ(director.requests().size(), 1u);
  const ActiveRequest& r = director.requests().begin()->second;
  EXPECT_EQ(r.source, camera::RequestSource::team_belief);
  EXPECT_EQ(r.request.region.bounds().xmin, 300 - 20);
  EXPECT_EQ(r.request.region.bounds().ymax, 200 + 15);
  EXPECT_EQ(r.request.z, 40) << "request-z defaults to zmin";

  context.clock().run_for(seconds(1));
  // The fire's 40 x 30 box is smaller than any frame: every frame around it satisfies it fully.
  const camera::Box view = camera::frame_box(o.camera, director.last()->result.frame);
  EXPECT_TRUE(view.xmin <= 280 && view.xmax >= 320 && view.ymin <= 185 && view.ymax >= 215);
  EXPECT_GE(director.last()->result.satisfaction, 0.9);
  const auto seen = context.of("FireInView");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].id(), fire.role.str());
  EXPECT_EQ(*seen[0].get("in-view"), Value(true));
  EXPECT_GT(real(seen[0], "satisfaction"), 0.9);

  director.revoked(fire, RevokeReason::PlanEnded);
  EXPECT_TRUE(director.requests().empty());
  ASSERT_EQ(context.of("FireInView").size(), 2u);
  EXPECT_EQ(*context.of("FireInView").back().get("in-view"), Value(false))
      << "no longer watched: not in view";
  EXPECT_TRUE(context.finished.empty()) << "a watch is held, never done, until its plan ends";
}

TEST(CameraDirector, CommandsTheCameraWhichTakesItsServoTime) {
  RecordingContext context{"director"};
  auto ptz = std::make_shared<SimulatedPtz>(DirectorOptions{}.camera, seconds(0.4));
  DirectorOptions o;
  o.camera_device = ptz;
  CameraDirector director(o);
  director.attach(context);
  director.submit(from_person(frame_sized(100, 100, 40, 40)));
  context.clock().run_for(seconds(1));
  EXPECT_TRUE(ptz->moving());
  EXPECT_EQ(ptz->frame(), (camera::Frame{250, 250, 80})) << "still where it started";
  context.clock().run_for(seconds(0.4));
  EXPECT_FALSE(ptz->moving());
  EXPECT_EQ(ptz->frame(), director.last()->result.frame);
  context.clock().run_for(seconds(3));
  EXPECT_EQ(ptz->moves(), 1u) << "the same frame again is no move";
}

TEST(SimulatedPtz, ClampsItsTargetAndAReplacedMoveTakesAFullServoTime) {
  RecordingContext context{"director"};
  SimulatedPtz ptz(camera::Camera{500, 500, 40, 80, 4, 3}, seconds(1), camera::Frame{0, 0, 40});
  EXPECT_THROW(ptz.move_to({1, 1, 40}), std::logic_error) << "not attached";
  ptz.attach(context.executor());
  std::vector<PtzEvent> events;
  const auto id = ptz.observe([&](const PtzEvent& e) { events.push_back(e); });
  ptz.move_to({600, -5, 200});
  EXPECT_EQ(ptz.target(), (camera::Frame{500, 0, 80}));
  context.clock().run_for(seconds(0.5));
  ptz.move_to({100, 100, 50});
  context.clock().run_for(seconds(0.9));
  EXPECT_TRUE(ptz.moving());
  context.clock().run_for(seconds(0.1));
  EXPECT_FALSE(ptz.moving());
  EXPECT_EQ(ptz.frame(), (camera::Frame{100, 100, 50}));
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[2].kind, PtzEvent::Kind::arrived);
  ptz.unobserve(id);
  ptz.move_to({0, 0, 40});
  EXPECT_EQ(events.size(), 3u);
  EXPECT_THROW(SimulatedPtz(camera::Camera{500, 500, 40, 80, 4, 3}, seconds(-1)),
               std::invalid_argument);
}

TEST(CameraRap, ReportsWhereTheCameraIsAndPointsItForARole) {
  RecordingContext context("cam");
  auto ptz = std::make_shared<SimulatedPtz>(camera::Camera{500, 500, 40, 80, 4, 3}, seconds(1));
  CameraRap rap(CameraRapOptions{ptz, "CameraState", "PointCamera"});
  rap.attach(context);
  ASSERT_EQ(context.of("CameraState").size(), 1u);
  EXPECT_EQ(*context.of("CameraState")[0].get("moving"), Value(false));
  EXPECT_EQ(real(context.of("CameraState")[0], "z"), 80);

  const RoleInfo point = role_with(
      "PointCamera", {Field{"x", Value(120.0)}, Field{"y", Value(90.0)}, Field{"z", Value(45.0)}},
      "Look At");
  rap.offer(7, point);
  rap.offer(8, role_with("PointCamera", {Field{"x", Value(1.0)}}, "Look At"));
  EXPECT_EQ(context.answers, (std::vector<std::pair<OfferId, bool>>{{7, true}, {8, false}}));
  rap.assigned(point);
  const auto moving = context.of("CameraState").back();
  EXPECT_EQ(*moving.get("moving"), Value(true));
  EXPECT_EQ(real(moving, "target-x"), 120);
  EXPECT_TRUE(context.finished.empty());
  context.clock().run_for(seconds(1));
  ASSERT_EQ(context.finished.size(), 1u);
  EXPECT_EQ(context.finished[0], point.role);
  const auto there = context.of("CameraState").back();
  EXPECT_EQ(*there.get("moving"), Value(false));
  EXPECT_EQ(real(there, "x"), 120);
  EXPECT_EQ(real(there, "z"), 45);
  rap.assigned(role_with("Sweep", {}, "Patrol"));
  EXPECT_EQ(context.gave_up.size(), 1u);
}

}  // namespace

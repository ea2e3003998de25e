// The camera RAPs from their roster entries, and what the director leaves in its SQLite store.
#include <memory>

#include <gtest/gtest.h>

#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/testing/recording_context.hpp>

#include "camera_roles.hpp"

namespace {

using namespace rapteam;
using namespace rapteam::camera_adapter;
using camera_test::role_with;
using rapteam::testing::RecordingContext;

top::RapSpec entry(std::string id, std::string adapter,
                   std::map<std::string, std::string, std::less<>> parameters) {
  top::RapSpec spec;
  spec.id = std::move(id);
  spec.adapter = std::move(adapter);
  spec.parameters = std::move(parameters);
  spec.capabilities = {{"WatchFire", 1.0}};
  spec.where = rapteam::SourceLocation{"roster.xml", 7, 3};
  return spec;
}

TEST(CameraDirectorRoster, ParametersSetTheSearchTheRangesAndTheRequests) {
  const DirectorOptions o = director_options(entry("director", "camera.director",
                                                   {{"period", "0.5"},
                                                    {"eps", "0.05"},
                                                    {"algorithm", "lattice"},
                                                    {"w", "1000"},
                                                    {"h", "400"},
                                                    {"zmin", "20"},
                                                    {"zmax", "100"},
                                                    {"kx", "16"},
                                                    {"ky", "9"},
                                                    {"x-field", "east"},
                                                    {"request-width", "12"},
                                                    {"belief", "Frame"}}));
  EXPECT_EQ(o.name, "director");
  EXPECT_EQ(o.period, seconds(0.5));
  EXPECT_EQ(o.search.epsilon, 0.05);
  EXPECT_EQ(o.search.algorithm, camera::Algorithm::exhaustive_lattice);
  EXPECT_EQ(o.camera.w, 1000);
  EXPECT_EQ(o.camera.kx, 16);
  EXPECT_EQ(o.roles.capabilities, std::vector<std::string>{"WatchFire"})
      << "watches what the roster says it can do";
  EXPECT_EQ(o.roles.x_field, "east");
  EXPECT_EQ(o.roles.width, 12);
  EXPECT_EQ(o.roles.z, 20) << "request-z defaults to zmin";
  EXPECT_EQ(o.frame_class, "Frame");
  EXPECT_EQ(o.store, nullptr);
}

TEST(CameraDirectorRoster, MistakesNameThePlaceTheRapAndTheParameter) {
  auto message = [](std::map<std::string, std::string, std::less<>> parameters) {
    try {
      (void)director_options(entry("dir", "camera.director", std::move(parameters)));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"perod", "1"}}),
            "roster.xml:7:3: camera director 'dir': unknown parameter 'perod'; did you mean "
            "'period'?");
  EXPECT_EQ(message({{"eps", "1"}}),
            "roster.xml:7:3: camera director 'dir': parameter 'eps' must be a number between 0 "
            "and 1; found '1'");
  EXPECT_NE(message({{"eps", "nan"}}).find("parameter 'eps'"), std::string::npos);
  EXPECT_NE(message({{"algorithm", "fast"}}).find("'bnb'"), std::string::npos);
  EXPECT_NE(message({{"zmin", "90"}}).find("zmin"), std::string::npos) << "zmin above zmax";
  EXPECT_NE(message({{"period", "0"}}).find("'period'"), std::string::npos);
  EXPECT_NE(message({{"threads", "1.5"}}).find("'threads'"), std::string::npos);
  EXPECT_NE(camera_spec(entry("cam", "camera.ptz", {})).servo, Duration::zero());
  EXPECT_THROW((void)camera_spec(entry("cam", "camera.ptz", {{"servo", "-1"}})),
               std::invalid_argument);
}

TEST(CameraDirectorRoster, TheFactoryLinksTheDirectorToTheCameraItNames) {
  auto roster = std::make_shared<top::Roster>(
      std::vector<top::TeamSpec>{},
      std::vector<top::RapSpec>{
          entry("director", "camera.director", {{"camera", "cam"}}),
          entry("cam", "camera.ptz", {{"w", "800"}, {"h", "600"}, {"servo", "0.25"}}),
          entry("bad", "camera.director", {{"camera", "director"}})});
  CameraAdapters adapters(roster);
  auto director = adapters.make(roster->raps()[0]);
  auto cam = adapters.make(roster->raps()[1]);
  ASSERT_NE(director, nullptr);
  ASSERT_NE(cam, nullptr);
  EXPECT_EQ(adapters.director("director"), director.get());
  EXPECT_EQ(adapters.director("director")->options().camera.w, 800) << "the camera's ranges";
  EXPECT_EQ(adapters.camera("cam")->servo_time(), seconds(0.25));
  EXPECT_EQ(adapters.director("director")->options().camera_device, adapters.camera("cam"));
  EXPECT_THROW((void)adapters.make(roster->raps()[2]), std::invalid_argument)
      << "a director is not a camera";
  EXPECT_EQ(adapters.make(entry("walker", "scripted", {})), nullptr);
}

TEST(CameraDirectorStore, KeepsEveryRequestAndEveryPeriodsFrame) {
  auto store = std::make_shared<camera::FrameStore>(":memory:");
  RecordingContext context{"director"};
  DirectorOptions o;
  o.roles.capabilities = {"WatchFire"};
  o.store = store;
  o.stopwatch = [&context] { return context.now().time_since_epoch(); };
  CameraDirector director(o);
  director.attach(context);
  const auto square = [](double x, double y) {
    return camera::Request{camera::Polygon::rectangle({x - 20, y - 15, x + 20, y + 15}), 40};
  };
  director.submit(FrameRequest{camera::RequestSource::person, "ann", square(100, 100), {}});
  director.submit(
      FrameRequest{camera::RequestSource::motion_sensor, "pir", square(400, 400), seconds(1.5)});
  const RoleInfo fire = role_with("WatchFire", {Field{"x", Value(250.0)}, Field{"y", Value(50.0)}});
  director.assigned(fire);
  context.clock().run_for(seconds(2));
  director.revoked(fire, RevokeReason::PlanEnded);
  context.clock().run_for(seconds(1));

  const auto session = store->session(director.session());
  ASSERT_TRUE(session.has_value());
  EXPECT_EQ(session->label, "director");
  EXPECT_EQ(session->epsilon, 0.1);
  const auto requests = store->requests(director.session());
  ASSERT_EQ(requests.size(), 3u);
  EXPECT_EQ(requests[0].source, camera::RequestSource::person);
  EXPECT_FALSE(requests[0].departure.has_value());
  EXPECT_EQ(requests[1].source, camera::RequestSource::motion_sensor);
  EXPECT_EQ(requests[1].arrival, 1u);
  EXPECT_EQ(requests[1].departure, 2u) << "lapsed at 1.5 s: gone from period 2";
  EXPECT_EQ(requests[2].source, camera::RequestSource::team_belief);
  EXPECT_EQ(requests[2].departure, 3u) << "revoked after period 2";
  const auto frames = store->frames(director.session());
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].active_requests, 3u);
  EXPECT_EQ(frames[1].active_requests, 2u);
  EXPECT_EQ(frames[2].active_requests, 1u);
  EXPECT_EQ(frames[2].frame, director.last()->result.frame);
  EXPECT_EQ(frames[2].elapsed_us, 0u) << "the simulated stopwatch does not move during a search";
}

}  // namespace

// The camera director in a team: proxies on the deterministic in-process transport with a
// simulated clock. A spotter reports fires; one "Watch Fire" plan per fire gives the director a
// role bound to the fire's x and y; the director frames the fires, the camera follows, and the
// frame is a belief the team's plans can use.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <rapteam/camera_adapter/roster_options.hpp>
#include <rapteam/testing.hpp>
#include <rapteam/top/loader.hpp>

#include "camera_roles.hpp"

namespace rapteam::testing {
namespace {

using camera_adapter::CameraAdapters;
using camera_adapter::CameraDirector;
using camera_test::real;

const std::string kRoster = R"(<Roster>
  <Team Name="Response Team"/>
  <Rap Id="director" Kind="agent" Adapter="camera.director" Capacity="100">
    <Member Team="Response Team"/>
    <Capability Name="WatchFire" Value="1"/>
    <Parameter Name="camera" Value="cam"/>
    <Parameter Name="period" Value="1"/>
    <Parameter Name="coverage-belief" Value="FireInView"/>
  </Rap>
  <Rap Id="cam" Kind="robot" Adapter="camera.ptz" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="PointCamera" Value="1"/>
    <Parameter Name="servo" Value="0.5"/>
  </Rap>
  <Rap Id="spotter" Kind="person" Adapter="scripted">
    <Member Team="Response Team"/>
    <Capability Name="Report" Value="1"/>
  </Rap>
</Roster>)";

const std::string kPlans = R"(<TeamPlans>
  <TeamPlanTemplate Name="Watch Fire">
    <Team><Id Name="Response Team"/></Team>
    <Precondition Class="Fire">
      <Key Name="location" Type="Input"/>
      <Key Name="x" Type="Input"/>
      <Key Name="y" Type="Input"/>
      <Key Name="extinguished" Value="false"/>
    </Precondition>
    <Postcondition Type="achieved" Class="Fire"><Key Name="extinguished" Value="true"/></Postcondition>
    <Role Name="WatchFire"/>
  </TeamPlanTemplate>
</TeamPlans>)";

Belief fire(const std::string& where, double x, double y, bool out = false) {
  return Belief("Fire", where)
      .set("location", where)
      .set("x", x)
      .set("y", y)
      .set("extinguished", out);
}

// Whether a frame of the default camera holds the whole 40 x 30 request around (x, y).
bool sees(const camera::Frame& frame, double x, double y) {
  const camera::Box view = camera::frame_box(camera::Camera{500, 500, 40, 80, 4, 3}, frame);
  return view.xmin <= x - 20 && view.xmax >= x + 20 && view.ymin <= y - 15 && view.ymax >= y + 15;
}

class CameraDirectorInATeam : public PlanTest {
 protected:
  void SetUp() override {
    HarnessOptions options;
    options.adapters = [this](const top::RapSpec& spec) -> std::unique_ptr<RapAdapter> {
      if (!adapters_) {
        // The factory sees one entry at a time; the camera link needs the whole roster.
        adapters_ = std::make_shared<CameraAdapters>(roster());
      }
      return adapters_->make(spec);
    };
    load(kRoster, kPlans, std::move(options));
  }
  static std::shared_ptr<const top::Roster> roster() {
    return std::make_shared<const top::Roster>(top::load_roster_from_text(kRoster).get());
  }
  CameraDirector& director() { return *adapters_->director("director"); }
  const Belief* belief(const std::string& proxy, const std::string& cls, const std::string& id) {
    const auto* record = team().proxy(proxy).belief(cls, id);
    return record ? &record->belief : nullptr;
  }

  std::shared_ptr<CameraAdapters> adapters_;
};

TEST_F(CameraDirectorInATeam, TheCameraFollowsTheFires) {
  sense("spotter", fire("b3", 100, 400));
  advance(seconds(1.1));
  ASSERT_EQ(director().requests().size(), 1u) << "the Watch Fire role went to the director";
  EXPECT_EQ(director().requests().begin()->second.source, camera::RequestSource::team_belief);
  advance(seconds(1));
  const Belief* frame = belief("director", "CameraFrame", "director");
  ASSERT_NE(frame, nullptr);
  EXPECT_TRUE(
      sees(camera::Frame{real(*frame, "x"), real(*frame, "y"), real(*frame, "z")}, 100, 400));
  // The camera got there (servo 0.5 s) and says so to the team.
  const auto cam = adapters_->camera("cam");
  EXPECT_FALSE(cam->moving());
  EXPECT_TRUE(sees(cam->frame(), 100, 400));
  const Belief* state = belief("cam", "CameraState", "cam");
  ASSERT_NE(state, nullptr);
  EXPECT_EQ(real(*state, "x"), cam->frame().x);
  EXPECT_EQ(*state->get("moving"), Value(false));
  const Belief* seen =
      belief("director", "FireInView", "Watch Fire[location=b3,x=100,y=400]/WatchFire");
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(*seen->get("in-view"), Value(true));

  // A second fire far away: one frame cannot hold both at full resolution, but it serves both.
  sense("spotter", fire("b7", 400, 100));
  advance(seconds(2));
  EXPECT_EQ(director().requests().size(), 2u);
  EXPECT_GT(director().last()->result.satisfaction, 0.9) << "at least one fire fully in view";

  // The first fire is out: its plan ends, its role is revoked, the camera turns to the other.
  sense("spotter", fire("b3", 100, 400, true));
  advance(seconds(2));
  ASSERT_EQ(director().requests().size(), 1u);
  EXPECT_TRUE(sees(director().last()->result.frame, 400, 100));
  EXPECT_FALSE(sees(director().last()->result.frame, 100, 400));
  EXPECT_TRUE(sees(cam->frame(), 400, 100));
}

TEST_F(CameraDirectorInATeam, PeopleAndSensorsShareTheCameraWithTheTeam) {
  // A request made on the director's executor, as a web front end hands it over.
  team().team().executor().post([this] {
    director().submit(camera_adapter::FrameRequest{
        camera::RequestSource::person, "chief",
        camera::Request{camera::Polygon::rectangle({200, 200, 360, 320}), 40}, std::nullopt});
  });
  advance(seconds(1.5));
  const Belief* frame = belief("director", "CameraFrame", "director");
  ASSERT_NE(frame, nullptr);
  EXPECT_NEAR(real(*frame, "x"), 280, 10);
  EXPECT_NEAR(real(*frame, "y"), 260, 10);
  EXPECT_GE(real(*frame, "satisfaction"), 0.9);
}

}  // namespace
}  // namespace rapteam::testing

// Unit-testing team plans with GoogleTest (docs/testing-plans.md). Derive a test from PlanTest,
// load a roster and plans (inline XML next to the assertions is the house style), let RAPs sense
// beliefs, move simulated time, and assert on plans, roles and messages by name:
//
//   TEST_F(FightFire, OneBrigadeTakesTheFire) {
//     load(kRoster, kPlans);
//     sense("brigade-1", fire("b3"));
//     settle();
//     EXPECT_EQ(holder("brigade-1", "Fight Fire", at("b3"), "Primary"), "brigade-1");
//   }
//
// Everything runs on the deterministic in-process transport with a simulated clock: no sleeps,
// the same run every time.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include <rapteam/testing/scripted_rap.hpp>
#include <rapteam/testing/team_harness.hpp>

namespace rapteam::testing {

class PlanTest : public ::testing::Test {
 protected:
  /// Builds the team; a load error fails the test with every FILE:LINE:COL diagnostic.
  void load(std::string_view roster_xml, std::string_view plans_xml, HarnessOptions options = {}) {
    try {
      harness_ = std::make_unique<TeamHarness>(
          TeamHarness::from_text(roster_xml, plans_xml, std::move(options)));
    } catch (const rapteam::LoadError& error) {
      std::string text;
      for (const auto& d : error.diagnostics()) {
        text += d.str() + "\n";
      }
      FAIL() << "the team did not load:\n" << text;
    }
  }

  TeamHarness& team() {
    if (!harness_) {
      throw std::logic_error("call load() before using the team");
    }
    return *harness_;
  }
  ScriptedRap& rap(std::string_view id) { return team().rap(id); }

  void sense(std::string_view id, Belief belief) { team().sense(id, std::move(belief)); }
  void advance(Duration duration) { team().advance(duration); }
  /// Runs until the team is idle; fails the test if it never is.
  void settle() { ASSERT_TRUE(team().settle()) << "the team never went idle"; }

  std::optional<RapId> holder(std::string_view proxy, std::string_view plan, const Binding& binding,
                              std::string_view label) {
    return team().holder(proxy, plan, binding, label);
  }
  const state::PlanInstance* plan(std::string_view proxy, std::string_view plan_template,
                                  const Binding& binding) {
    return team().plan(proxy, plan_template, binding);
  }
  std::uint64_t messages(MessageType type) const { return harness_->messages(type); }

 private:
  std::unique_ptr<TeamHarness> harness_;
};

}  // namespace rapteam::testing

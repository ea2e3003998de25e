// communicate? (seed 003, Algorithm 1, lines 3-4, as STEAM decides it): a proxy tells its
// teammates a fact when p_unknown x cost_of_miscoordination > recipients x cost_of_message, with
// the costs of the roster's <Team><Communication>. "Done" always goes: a Sequence waits for it.
#include <gtest/gtest.h>

#include "rescue_team.hpp"

namespace rapteam::testing {
namespace {

/// Five RAPs in one team, with the given communication costs.
std::string roster_with_costs(const std::string& communication) {
  return R"(<Roster>
  <Team Name="Response Team" MaxAsked="100%">
    <Communication )" +
         communication + R"(/>
  </Team>
  <Rap Id="brigade-1" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.9"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.6"/>
  </Rap>
  <Rap Id="brigade-3" Kind="agent" Adapter="scripted" Capacity="1">
    <Member Team="Response Team"/><Capability Name="FightFire" Value="0.3"/>
  </Rap>
  <Rap Id="chief" Kind="person" Adapter="scripted" AllocationExpert="true">
    <Member Team="Response Team"/><Autonomy Policy="autonomous"/>
  </Rap>
  <Rap Id="observer" Kind="agent" Adapter="scripted">
    <Member Team="Response Team"/>
  </Rap>
</Roster>)";
}

const RoleRef kPrimary{"Fight Fire[location=b3]", "Primary"};

class Communication : public PlanTest {
 protected:
  /// Capability reports sent when brigade-1 reports a new capability, under `costs`. (Before
  /// issue 11 this took a fire and counted the load report; a load change the role-accepted
  /// already told the members is no news now, MessageEconomy.ALoadChange...)
  std::uint64_t capability_reports(const std::string& costs) {
    load(roster_with_costs(costs), kFightFire);
    settle();
    const std::uint64_t before = messages(MessageType::CapabilityInfo);
    team().proxy("brigade-1").context().report_capability("FightFire", 0.5);
    settle();
    return messages(MessageType::CapabilityInfo) - before;
  }

  /// RoleProgress messages sent when brigade-1 reports half-way, then done, under `costs`.
  std::pair<std::uint64_t, std::uint64_t> progress_reports(const std::string& costs) {
    load(roster_with_costs(costs), kFightFire);
    sense("observer", fire("b3"));
    settle();
    EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
    const std::uint64_t start = messages(MessageType::RoleProgress);
    team().proxy("brigade-1").context().progress(kPrimary, 0.5);
    settle();
    const std::uint64_t halfway = messages(MessageType::RoleProgress);
    rap("brigade-1").done(kPrimary);
    settle();
    return {halfway - start, messages(MessageType::RoleProgress) - halfway};
  }
};

// Four teammates hear a capability report: 1 x 1 x 20 > 4 x 1 says tell them, one message each.
TEST_F(Communication, CapabilityIsToldOnlyWhenMiscoordinationCostsMore) {
  EXPECT_EQ(capability_reports(R"(CostOfMessage="1" CostOfMiscoordination="20" PUnknown="1")"), 4u);
}

TEST_F(Communication, CapabilityIsNotToldWhenMessagesCostMore) {
  // 1 x 20 > 4 x 10 is false.
  EXPECT_EQ(capability_reports(R"(CostOfMessage="10" CostOfMiscoordination="20" PUnknown="1")"),
            0u);
}

TEST_F(Communication, CapabilityIsNotToldWhenTeammatesProbablyKnowIt) {
  // 0.1 x 20 > 4 x 1 is false: teammates likely know already.
  EXPECT_EQ(capability_reports(R"(CostOfMessage="1" CostOfMiscoordination="20" PUnknown="0.1")"),
            0u);
}

TEST_F(Communication, CapabilityIsNotToldWhenTheCostsAreEqual) {
  // 1 x 4 > 4 x 1 is false: the rule is strict.
  EXPECT_EQ(capability_reports(R"(CostOfMessage="1" CostOfMiscoordination="4" PUnknown="1")"), 0u);
}

TEST_F(Communication, ProgressIsToldOnlyWhenMiscoordinationCostsMore) {
  const auto cheap = progress_reports(R"(CostOfMessage="1" CostOfMiscoordination="20")");
  EXPECT_GE(cheap.first, 1u) << "progress goes to the plan's other members";
  const auto dear = progress_reports(R"(CostOfMessage="100" CostOfMiscoordination="20")");
  EXPECT_EQ(dear.first, 0u) << "progress is not worth a message";
}

TEST_F(Communication, DoneIsToldWhateverTheCost) {
  const auto dear = progress_reports(R"(CostOfMessage="100" CostOfMiscoordination="20")");
  EXPECT_GE(dear.second, 1u);
  EXPECT_EQ(holder("observer", "Fight Fire", at("b3"), "Primary"), "brigade-1");
  const auto* instance = plan("observer", "Fight Fire", at("b3"));
  ASSERT_NE(instance, nullptr);
  EXPECT_EQ(instance->roles[*instance->role_index("Primary")].status,
            state::RoleState::Status::Done)
      << "the observer learnt it is done";
}

}  // namespace
}  // namespace rapteam::testing

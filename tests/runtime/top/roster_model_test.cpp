#include <gtest/gtest.h>

#include <rapteam/top/roster_model.hpp>

namespace rapteam::top {
namespace {

TEST(MaxAsked, ACountBeyondAnIntIsRefusedNotConverted) {
  EXPECT_EQ(MaxAsked::parse("2147483647")->value, 2147483647.0);
  EXPECT_FALSE(MaxAsked::parse("2147483648").has_value());
  EXPECT_FALSE(MaxAsked::parse("1844674407370955161609551616").has_value());
}

// Every reader (roster, scenario, plan test, team script, run and bench options) refused a share
// above 100 % on its own, and the plan-test loader did not; the parser refuses it for all.
TEST(MaxAsked, APercentageAboveAHundredIsRefusedByTheParserItself) {
  EXPECT_EQ(MaxAsked::parse("100%")->value, 100.0);
  EXPECT_FALSE(MaxAsked::parse("100.5%").has_value());
  EXPECT_FALSE(MaxAsked::parse("1000%").has_value());
}

TEST(MaxAsked, ParsesTheThreeFormsTheSeedUses) {
  EXPECT_EQ(MaxAsked::parse("0%")->kind, MaxAsked::Kind::Percent);
  EXPECT_EQ(MaxAsked::parse("100%")->value, 100.0);
  EXPECT_EQ(MaxAsked::parse("infinite")->kind, MaxAsked::Kind::Infinite);
  EXPECT_EQ(MaxAsked::parse("3")->kind, MaxAsked::Kind::Count);
  EXPECT_EQ(MaxAsked::parse("3")->value, 3.0);
}

TEST(MaxAsked, RejectsWhatIsNotACountOrPercentage) {
  EXPECT_FALSE(MaxAsked::parse(""));
  EXPECT_FALSE(MaxAsked::parse("-1"));
  EXPECT_FALSE(MaxAsked::parse("2.5"));
  EXPECT_FALSE(MaxAsked::parse("ten"));
  EXPECT_FALSE(MaxAsked::parse("%"));
}

TEST(Roster, ListsTeamMembersInRosterOrder) {
  RapSpec a{.id = "a", .teams = {"T"}};
  RapSpec b{.id = "b", .teams = {"T"}};
  Roster roster({TeamSpec{.name = "T"}}, {a, b});
  ASSERT_EQ(roster.members("T").size(), 2u);
  EXPECT_EQ(roster.raps()[roster.members("T")[1]].id, "b");
  EXPECT_TRUE(roster.members("nobody").empty());
}

}  // namespace
}  // namespace rapteam::top

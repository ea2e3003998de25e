#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/core/did_you_mean.hpp>

namespace rapteam {
namespace {

using Names = std::vector<std::string>;

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("sitting", "kitten"), 3u);  // symmetric
}

TEST(EditDistance, ASwappedPairIsOneTypo) {
  EXPECT_EQ(edit_distance("Nmae", "Name"), 1u);
  EXPECT_EQ(edit_distance("esp", "eps"), 1u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);  // optimal string alignment, not full Damerau
}

TEST(EditDistance, IgnoresLetterCase) {
  EXPECT_EQ(edit_distance("FIGHTFIRE", "FightFire"), 0u);
}

TEST(EditDistance, OfLongStringsNeedsOnlyAFewRows) {
  // 5 000 x 5 000 cells would be 200 MB as a full table; three rows are 120 kB.
  const std::string a(5'000, 'a');
  std::string b = a;
  b[2'500] = 'b';
  EXPECT_EQ(edit_distance(a, b), 1u);
}

TEST(DidYouMean, SuggestsTheClosestNearMiss) {
  const std::vector<std::string> names{"FightFire", "RescueCivilian", "Patrol"};
  EXPECT_EQ(did_you_mean("FigthFire", names), "FightFire");
  EXPECT_EQ(did_you_mean("patrol", names), "Patrol");      // letter case alone is a typo
  EXPECT_EQ(did_you_mean("Patrol", names), std::nullopt);  // the word itself: nothing to suggest
  EXPECT_EQ(did_you_mean("Nothing", names), std::nullopt);
}

TEST(DidYouMean, NeverReplacesTheWholeOfAShortWord) {
  EXPECT_EQ(did_you_mean("ab", Names{"xy"}), std::nullopt);
  EXPECT_EQ(did_you_mean("ab", Names{"ax"}), "ax");
}

TEST(DidYouMean, TakesStringViewsOfJsonKeys) {
  const std::vector<std::string_view> keys{"sigma", "ratio", "votes"};
  EXPECT_EQ(did_you_mean("sigam", keys), "sigma");
  EXPECT_EQ(did_you_mean("raito", keys), "ratio");
}

TEST(DidYouMean, OfAHugeNameIsSkippedNotQuadratic) {
  // Issue 10: a 2 MB attribute value compared with every short name must cost linear time and no
  // quadratic memory; no short name can be a typo of it.
  const std::string huge(2 * 1024 * 1024, 'F');
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(did_you_mean(huge, Names{"FightFire", "F", std::string(100, 'F')}), std::nullopt);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_EQ(did_you_mean("Fight", Names{huge}), std::nullopt);
}

}  // namespace
}  // namespace rapteam

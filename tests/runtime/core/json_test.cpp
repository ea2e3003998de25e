// The checked JSON reader the sdv and frame inputs are read with.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <rapteam/core/json.hpp>

namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string error_of(std::string_view text) {
  try {
    static_cast<void>(rapteam::json::read(text));
  } catch (const rapteam::json::ReadError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonRead, ReadsAnObject) {
  const auto j = rapteam::json::read(R"({"width": 10, "votes": [{"x": 1}, {"x": 2}]})");
  EXPECT_EQ(j.at("width"), 10);
  EXPECT_EQ(j.at("votes").size(), 2u);
}

TEST(JsonRead, ADuplicateKeyIsAnErrorNamingTheKey) {
  EXPECT_THAT(error_of(R"({"width": 10, "width": 20})"),
              HasSubstr(R"(key "width" appears twice in the same object)"));
}

TEST(JsonRead, ADuplicateKeyInAnObjectOfAnArrayNamesTheArray) {
  EXPECT_THAT(error_of(R"({"votes": [{"x": 1}, {"x": 1, "y": 2, "x": 3}]})"),
              HasSubstr(R"(key "x" appears twice in the same object (in "votes[]"))"));
}

TEST(JsonRead, TheSameKeyInTwoObjectsIsFine) {
  EXPECT_EQ(error_of(R"({"a": {"x": 1}, "b": {"x": 2}, "x": 3})"), "");
}

TEST(JsonRead, ANulByteIsReportedAsANulWithItsPlace) {
  const std::string text("{\"width\":\n 1\0 }", 15);
  const std::string e = error_of(text);
  EXPECT_THAT(e, HasSubstr("a NUL byte at line 2, column 3"));
  EXPECT_THAT(e, Not(HasSubstr("end of input")));
}

TEST(JsonRead, MalformedJsonKeepsNlohmannsWordsWithoutItsPrefix) {
  const std::string e = error_of(R"({"width": })");
  EXPECT_THAT(e, HasSubstr("syntax error"));
  EXPECT_THAT(e, Not(HasSubstr("[json.exception")));
}

}  // namespace

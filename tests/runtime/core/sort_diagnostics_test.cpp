#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/core/diagnostic.hpp>

namespace rapteam {
namespace {

std::vector<std::string> printed(const std::vector<Diagnostic>& ds) {
  std::vector<std::string> out;
  for (const auto& d : ds) {
    out.push_back(d.where.str() + " " + d.message);
  }
  return out;
}

TEST(SortDiagnostics, OrdersByFileAsNamedThenLineAndColumn) {
  std::vector<Diagnostic> ds{{{"b.xml", 1, 1}, "b1"},
                             {{"a.xml", 9, 2}, "a9"},
                             {{"other.xml", 1, 1}, "other"},
                             {{"a.xml", 2, 7}, "a2"},
                             {{"a.xml", 2, 3}, "a2c3"}};
  sort_diagnostics(ds, {"b.xml", "a.xml"});
  EXPECT_EQ(printed(ds), (std::vector<std::string>{"b.xml:1:1 b1", "a.xml:2:3 a2c3", "a.xml:2:7 a2",
                                                   "a.xml:9:2 a9", "other.xml:1:1 other"}));
}

TEST(SortDiagnostics, WithoutFileOrderByPositionKeepingTiesInOrder) {
  std::vector<Diagnostic> ds{
      {{"f", 3, 1}, "third"}, {{"f", 1, 1}, "first"}, {{"f", 1, 1}, "second"}};
  sort_diagnostics(ds);
  EXPECT_EQ(printed(ds), (std::vector<std::string>{"f:1:1 first", "f:1:1 second", "f:3:1 third"}));
}

}  // namespace
}  // namespace rapteam

// Telling document kinds apart by their root element, without reading or validating the rest.
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <rapteam/top/loader.hpp>

namespace rapteam::top {
namespace {

DocumentKind kind_of(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return sniff_document_kind(path);
}

TEST(DocumentKind, FromTheRootElement) {
  EXPECT_EQ(kind_of("k1.xml", "<?xml version=\"1.0\"?>\n<!-- plans -->\n<TeamPlans/>"),
            DocumentKind::Plans);
  EXPECT_EQ(kind_of("k2.xml", "<TeamPlanTemplate Name=\"A\">"), DocumentKind::Plans);
  EXPECT_EQ(kind_of("k3.xml", "<Roster>"), DocumentKind::Roster);
  EXPECT_EQ(kind_of("k4.xml", "<Scenario>"), DocumentKind::Other);
  EXPECT_EQ(kind_of("k5.xml", "<PlanTests>"), DocumentKind::PlanTests);
  EXPECT_EQ(kind_of("k6.xml", "<Something/>"), DocumentKind::Other);
  EXPECT_EQ(kind_of("k7.xml", ""), DocumentKind::Unknown);
  EXPECT_EQ(kind_of("k8.xml", std::string("\x89PNG\r\n\x1a\n\0\0", 10)), DocumentKind::Unknown);
  EXPECT_EQ(kind_of("k9.xml", "<!DOCTYPE x><Roster/>"), DocumentKind::Unknown);
  EXPECT_EQ(sniff_document_kind("/nonexistent.xml"), DocumentKind::Unknown);
}

TEST(DocumentKind, PlanWhoseRootStartTagEndsAfter64KiBIsStillAPlan) {
  const std::string comment = "<!-- " + std::string(70 * 1024, 'c') + " -->\n";
  EXPECT_EQ(kind_of("long-prolog.xml", comment + "<TeamPlanTemplate Name=\"A\"/>"),
            DocumentKind::Plans);
  EXPECT_EQ(
      kind_of("long-name.xml", "<TeamPlanTemplate Name=\"" + std::string(70 * 1024, 'n') + "\"/>"),
      DocumentKind::Plans);
  EXPECT_EQ(kind_of("long-roster.xml", comment + "<Roster/>"), DocumentKind::Roster);
}

TEST(DocumentKind, OfTheShippedFiles) {
  const std::string dir = std::string(RAPTEAM_SOURCE_DIR) + "/plans/rescue/";
  EXPECT_EQ(sniff_document_kind(dir + "fight-fire.xml"), DocumentKind::Plans);
  EXPECT_EQ(sniff_document_kind(dir + "roster.xml"), DocumentKind::Roster);
}

}  // namespace
}  // namespace rapteam::top

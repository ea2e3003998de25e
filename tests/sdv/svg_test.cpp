// The SVG drawing: a well-formed document with the heat map, outlines, votels and majority.
#include <string>

#include <gtest/gtest.h>

#include <rapteam/sdv/json_format.hpp>
#include <rapteam/sdv/svg.hpp>

namespace {

using namespace rapteam::sdv;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(SdvSvg, DrawsRegionsVotelsAndTheMajority) {
  const ParsedRequest parsed = parse_analysis_request(R"({
    "width": 640, "height": 480, "sigma": 10,
    "votes": [{"voter": "a<&>", "x": 150, "y": 150, "t": 1}, {"voter": "b", "x": 153, "y": 148, "t": 2},
              {"voter": "c", "x": 450, "y": 300, "t": 3}]
  })");
  ASSERT_TRUE(parsed) << parsed.error();
  const ImageAnalysis a = analyze_request(parsed.value());
  const std::string svg = render_svg(a.ensemble, a.consensus, parsed.value().votes);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 640 ", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(count(svg, "<path "), 2u);  // one outline per region
  EXPECT_EQ(count(svg, " majority</text>"), 1u);
  EXPECT_EQ(count(svg, "<title>a&lt;&amp;&gt;</title>"), 1u);  // voter ids are escaped
  EXPECT_EQ(count(svg, "</rect>"), 3u);                        // one square per votel
  EXPECT_GT(count(svg, "<rect "), 10u);                        // plus the heat map
}

}  // namespace

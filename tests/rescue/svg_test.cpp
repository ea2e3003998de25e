#include "rapteam/rescue/svg.hpp"

#include <cmath>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <xercesc/dom/DOM.hpp>
#include <xercesc/framework/MemBufInputSource.hpp>
#include <xercesc/parsers/XercesDOMParser.hpp>
#include <xercesc/sax/HandlerBase.hpp>
#include <xercesc/util/PlatformUtils.hpp>
#include <xercesc/util/XMLString.hpp>

#include "hand_made_city.hpp"
#include "rapteam/rescue/simulation.hpp"

namespace {

using namespace rapteam::rescue;
namespace xml = XERCES_CPP_NAMESPACE;

// Parses an SVG document with Xerces-C: well-formed, or the test fails.
class ParsedSvg {
 public:
  explicit ParsedSvg(const std::string& text) {
    xml::XMLPlatformUtils::Initialize();
    parser_ = std::make_unique<xml::XercesDOMParser>();
    parser_->setErrorHandler(&errors_);
    parser_->setDoNamespaces(true);
    const xml::MemBufInputSource source(reinterpret_cast<const XMLByte*>(text.data()), text.size(),
                                        "svg");
    parser_->parse(source);
  }
  ~ParsedSvg() {
    parser_.reset();
    xml::XMLPlatformUtils::Terminate();
  }
  ParsedSvg(const ParsedSvg&) = delete;
  ParsedSvg& operator=(const ParsedSvg&) = delete;

  bool well_formed() const { return parser_->getErrorCount() == 0; }
  std::string root_name() const {
    return text(parser_->getDocument()->getDocumentElement()->getTagName());
  }
  std::size_t count(const char* tag) const { return count_with(tag, nullptr, {}); }
  // The number of elements named `tag` whose `attribute` (if given) is `value`.
  std::size_t count_with(const char* tag, const char* attribute, const std::string& value) const {
    std::size_t n = 0;
    walk(parser_->getDocument()->getDocumentElement(), [&](const xml::DOMElement* e) {
      if (text(e->getTagName()) != tag) {
        return;
      }
      if (attribute == nullptr) {
        ++n;
        return;
      }
      XMLCh* attr = xml::XMLString::transcode(attribute);
      n += text(e->getAttribute(attr)) == value ? 1 : 0;
      xml::XMLString::release(&attr);
    });
    return n;
  }

 private:
  // Visits an element and all elements below it, in document order.
  template <typename Visit>
  static void walk(const xml::DOMElement* e, const Visit& visit) {
    visit(e);
    for (const xml::DOMElement* c = e->getFirstElementChild(); c != nullptr;
         c = c->getNextElementSibling()) {
      walk(c, visit);
    }
  }

  static std::string text(const XMLCh* s) {
    char* c = xml::XMLString::transcode(s);
    std::string out(c);
    xml::XMLString::release(&c);
    return out;
  }

  xml::HandlerBase errors_;
  std::unique_ptr<xml::XercesDOMParser> parser_;
};

TEST(Svg, CityMapIsAWellFormedSvgWithEveryBuildingAndUnit) {
  Scenario s = default_scenario();
  s.name = "map <test> & \"quotes\"";  // must be escaped
  Simulation sim(s);
  for (int i = 0; i < 10; ++i) {
    sim.step();
  }
  std::ostringstream out;
  write_city_map_svg(out, sim, CityMapOptions{.show_legend = false});
  const ParsedSvg svg(out.str());
  ASSERT_TRUE(svg.well_formed());
  EXPECT_EQ(svg.root_name(), "svg");
  // Buildings, blocks, the background and legend swatches are rects; buildings dominate.
  EXPECT_GE(svg.count("rect"), static_cast<std::size_t>(sim.city().building_count()));
  EXPECT_EQ(svg.count_with("circle", "fill", "#00c8e6"), 3u);  // three brigades
  EXPECT_EQ(svg.count_with("rect", "fill", "#1f5fe0"), 1u);    // one robot
  EXPECT_NE(out.str().find("map &lt;test&gt; &amp; &quot;quotes&quot;"), std::string::npos);
}

TEST(Svg, CityMapColoursBuildingsByFireState) {
  Scenario s = handmade::hand_made_city();
  const LotRef lot = handmade::add_building(s, {1, 1, 0, 0});
  handmade::add_building(s, {4, 4, 0, 0});
  s.ignitions = {Ignition{0, lot}};
  Simulation sim(s);
  sim.step();
  std::ostringstream out;
  write_city_map_svg(out, sim, CityMapOptions{.show_legend = false});
  const ParsedSvg svg(out.str());
  ASSERT_TRUE(svg.well_formed());
  // One group of heating buildings, one of unburnt ones.
  EXPECT_EQ(svg.count_with("g", "fill", "#ffd21f"), 1u);
  EXPECT_EQ(svg.count_with("g", "fill", "#b4b4b4"), 1u);
}

// Issue 9, item 21: the legend's colour for each thing drawn, by its label.
std::string swatch_colour(const std::string& svg, const std::string& label) {
  const std::regex swatch("fill=\"(#[0-9a-fA-F]{6})\"[^>]*/><text[^>]*>" + label + "</text>");
  std::smatch m;
  return std::regex_search(svg, m, swatch) ? m[1].str() : std::string();
}

// How far apart two colours look, roughly: the distance between them in RGB (0 to 441).
double colour_distance(const std::string& a, const std::string& b) {
  double sum = 0.0;
  for (std::size_t i = 1; i < 7; i += 2) {
    const double d =
        std::stoi(a.substr(i, 2), nullptr, 16) - std::stoi(b.substr(i, 2), nullptr, 16);
    sum += d * d;
  }
  return std::sqrt(sum);
}

TEST(Svg, BrigadesAreDrawnInAColourNoBuildingStateHas) {
  Simulation sim(default_scenario());
  std::ostringstream out;
  write_city_map_svg(out, sim);
  const std::string text = out.str();
  const std::string brigade = swatch_colour(text, "fire brigade");
  ASSERT_FALSE(brigade.empty());
  EXPECT_EQ(ParsedSvg(text).count_with("circle", "fill", brigade), 3u);
  for (int state = 0; state < kFireStateCount; ++state) {
    const std::string label(to_string(static_cast<FireState>(state)));
    const std::string colour = swatch_colour(text, label);
    ASSERT_FALSE(colour.empty()) << label;
    // Not merely another string: a red brigade on an inferno building (#d01010) reads as one.
    EXPECT_GT(colour_distance(colour, brigade), 100.0) << label << " " << colour;
  }
  EXPECT_GT(colour_distance(swatch_colour(text, "refuge"), brigade), 100.0);
}

TEST(Svg, ScorePlotIsAWellFormedSvgWithOneLinePerScore) {
  Simulation sim(default_scenario());
  for (int i = 0; i < 20; ++i) {
    sim.step();
  }
  std::ostringstream out;
  write_score_plot_svg(out, sim.score_history());
  const ParsedSvg svg(out.str());
  ASSERT_TRUE(svg.well_formed());
  EXPECT_EQ(svg.count("polyline"), 2u);
}

TEST(Svg, ScorePlotOfAnEmptyHistoryIsStillAnSvg) {
  std::ostringstream out;
  write_score_plot_svg(out, {});
  const ParsedSvg svg(out.str());
  ASSERT_TRUE(svg.well_formed());
  EXPECT_EQ(svg.count("polyline"), 0u);
}

}  // namespace

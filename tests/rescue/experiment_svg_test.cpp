// The experiment chart (issue 9, item 21): round numbers on its axes, and each bar's mean written
// clear of its standard-deviation whisker.
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <rapteam/rescue_team/experiment.hpp>

namespace rapteam::rescue_team {
namespace {

ExperimentResult table(double mean, double sd) {
  ExperimentResult result;
  for (const char* max_asked : {"0%", "100%", "infinite"}) {
    ConfigurationRow row;
    row.brigades = 3;
    row.max_asked = max_asked;
    row.destroyed_percent = {mean, sd, 15};
    row.chief_roles = {603.3, 245.7, 15};
    result.configurations.push_back(row);
    mean *= 0.8;
  }
  return result;
}

std::vector<double> numbers(const std::string& svg, const std::string& pattern, int group) {
  std::vector<double> out;
  const std::regex re(pattern);
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it) {
    out.push_back(std::stod((*it)[group].str()));
  }
  return out;
}

// A tick is round when it is a multiple of 1, 2, 2.5 or 5 times a power of ten.
bool round_step(double step) {
  const double power = std::pow(10.0, std::floor(std::log10(step)));
  const double m = step / power;
  for (const double nice : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (std::abs(m - nice) < 1e-9) {
      return true;
    }
  }
  return false;
}

TEST(ExperimentChart, AxisTicksAreRoundNumbersEvenlySpaced) {
  const std::string svg = experiment_svg(table(3.5, 1.27));
  // The tick labels are the right-aligned texts; each panel's start at 0.
  const auto ticks = numbers(svg, "text-anchor=\"end\">([0-9.e+-]+)</text>", 1);
  ASSERT_GE(ticks.size(), 6u);
  std::vector<std::vector<double>> panels;
  for (double t : ticks) {
    if (t == 0.0) {
      panels.emplace_back();
    }
    panels.back().push_back(t);
  }
  ASSERT_EQ(panels.size(), 2u);
  for (const auto& p : panels) {
    ASSERT_GE(p.size(), 3u);
    const double step = p[1] - p[0];
    EXPECT_TRUE(round_step(step)) << step;
    for (std::size_t i = 1; i < p.size(); ++i) {
      EXPECT_NEAR(p[i], step * static_cast<double>(i), 1e-9);
    }
  }
  // Table 1's largest whisker is 3.5 + 1.27 = 4.77: the axis goes to 5 in steps of 1 (or 2.5 ...).
  EXPECT_GE(panels[0].back(), 4.77);
  EXPECT_LT(panels[0].back(), 4.77 + panels[0][1]);
}

TEST(ExperimentChart, EachMeansLabelIsAboveItsWhisker) {
  const std::string svg = experiment_svg(table(3.5, 1.27));
  // Whisker caps are the short horizontal lines (10 px wide); each bar has two, its top cap first.
  const std::regex cap(
      "<line x1=\"([0-9.]+)\" y1=\"([0-9.]+)\" x2=\"([0-9.]+)\" y2=\"\\2\" "
      "stroke=\"#000\"/>");
  std::vector<double> tops;
  int k = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), cap); it != std::sregex_iterator();
       ++it, ++k) {
    if (k % 2 == 0) {
      tops.push_back(std::stod((*it)[2].str()));
    }
  }
  const auto labels =
      numbers(svg,
              "<text x=\"[0-9.]+\" y=\"([0-9.]+)\" font-size=\"11\" text-anchor=\"middle\">"
              "[0-9.]+</text>",
              1);
  ASSERT_EQ(tops.size(), 6u);
  ASSERT_EQ(labels.size(), tops.size());
  for (std::size_t i = 0; i < tops.size(); ++i) {
    // The text's baseline is above the cap, so its glyphs (above the baseline) do not cross it.
    EXPECT_LT(labels[i], tops[i]) << i;
  }
}

}  // namespace
}  // namespace rapteam::rescue_team

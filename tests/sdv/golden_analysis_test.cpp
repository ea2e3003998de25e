// Nothing lost (issue 16): the analysis `rapteam sdv` prints for a set of workloads, pinned to the
// output of the code before the issue-16 speed work. Every field (threshold, regions, majority,
// collaboration, each voter's membership) is compared through the command's own JSON text, so
// the pin is bit for bit: %.17g-exact doubles, not a tolerance. A workload is a seeded crowd
// (clusters and uniform noise) with the options each path of the analysis takes: the volume cut
// with both measures, the peak cut, 4- and 8-connectivity, sub-cells, per-voter shapes (separable
// and correlated), a narrower support, a non-square grid and votes that replace earlier ones.
// The expected values were printed by RAPTEAM_SDV_PRINT_GOLDEN=1 with the old code.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <rapteam/sdv/json_format.hpp>
#include <rapteam/sdv/request_analyzer.hpp>

namespace {

using namespace rapteam::sdv;

struct Workload {
  const char* name;
  std::size_t votes;
  const char* options;  // extra top-level JSON fields
  int shaped;           // every shaped-th vote gets its own sigma, every (2 shaped)-th a covariance
  bool revotes;         // every voter first votes elsewhere, earlier
};

// Votes on a 640 x 480 image: 70% around five centres, 30% uniform.
std::string request_json(const Workload& w) {
  std::mt19937_64 rng(16 + w.votes);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0), u(0.0, 1.0);
  std::normal_distribution<double> spread(0.0, 18.0);
  const double cx[] = {120, 480, 320, 200, 560};
  const double cy[] = {100, 140, 260, 400, 420};
  std::string out = std::string(R"({"width": 640, "height": 480, "sigma": 10)") +
                    (*w.options ? ", " : "") + w.options + R"(, "votes": [)";
  char buffer[256];
  bool first = true;
  const auto vote = [&](std::size_t i, double t) {
    double px = 0, py = 0;
    if (u(rng) < 0.3) {
      px = x(rng);
      py = y(rng);
    } else {
      const auto c = static_cast<std::size_t>(u(rng) * 5) % 5;
      px = std::clamp(cx[c] + spread(rng), 0.0, 640.0);
      py = std::clamp(cy[c] + spread(rng), 0.0, 480.0);
    }
    std::string shape;
    if (w.shaped > 0 && i % (2 * w.shaped) == 0) {
      shape = R"(, "covariance": [[150, 60], [60, 90]])";
    } else if (w.shaped > 0 && i % w.shaped == 0) {
      shape = R"(, "sigma": 16)";
    }
    std::snprintf(buffer, sizeof buffer,
                  R"(%s{"voter": "v%zu", "x": %.17g, "y": %.17g, "t": %g%s})", first ? "" : ", ", i,
                  px, py, t, shape.c_str());
    out += buffer;
    first = false;
  };
  if (w.revotes) {
    for (std::size_t i = 0; i < w.votes; ++i) {
      vote(i, 0.0);
    }
  }
  for (std::size_t i = 0; i < w.votes; ++i) {
    vote(i, 1.0 + static_cast<double>(i));
  }
  return out + "]}";
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : text) {
    h = (h ^ c) * 1099511628211ULL;
  }
  return h;
}

struct Golden {
  Workload workload;
  const char* threshold;  // %.17g
  int regions;
  int majority;        // 0: none
  std::uint64_t hash;  // FNV-1a of the whole compact output with elapsed_us = 0
};

// clang-format off
const Golden kGolden[] = {
#include "golden_analysis.inc"
};
// clang-format on

TEST(SdvGoldenAnalysis, OutputsEqualThoseOfTheCodeBeforeIssue16) {
  const bool print = std::getenv("RAPTEAM_SDV_PRINT_GOLDEN") != nullptr;
  for (const Golden& g : kGolden) {
    const ParsedRequest parsed = parse_analysis_request(request_json(g.workload));
    ASSERT_TRUE(parsed) << g.workload.name << ": " << parsed.error();
    const ImageAnalysis analysis = analyze_request(parsed.value());
    const std::string text = format_analysis(parsed.value(), analysis, 0.0, -1);
    char threshold[64];
    std::snprintf(threshold, sizeof threshold, "%.17g", analysis.consensus.threshold);
    const int majority = analysis.consensus.majority.value_or(0);
    const auto regions = static_cast<int>(analysis.consensus.regions.size());
    if (print) {
      std::printf("    {{\"%s\", %zu, R\"(%s)\", %d, %s}, \"%s\", %d, %d, 0x%016llxULL},\n",
                  g.workload.name, g.workload.votes, g.workload.options, g.workload.shaped,
                  g.workload.revotes ? "true" : "false", threshold, regions, majority,
                  static_cast<unsigned long long>(fnv1a(text)));
      continue;
    }
    EXPECT_STREQ(threshold, g.threshold) << g.workload.name;
    EXPECT_EQ(regions, g.regions) << g.workload.name;
    EXPECT_EQ(majority, g.majority) << g.workload.name;
    EXPECT_EQ(fnv1a(text), g.hash) << g.workload.name << ": " << text.substr(0, 400);
  }
}

// What `rapteam sdv` runs since issue 16's sixth round: working memory reserved for a request,
// then kept from one analysis to the next. One analyzer goes through every workload twice, the
// grid, shapes, options and vote counts changing from one to the next (larger and smaller than
// what it reserved), and each analysis is the pinned one.
TEST(SdvGoldenAnalysis, AReusedAnalyzerWithReservedMemoryGivesThePinnedOutputs) {
  RequestAnalyzer analyzer;
  const ParsedRequest first = parse_analysis_request(request_json(kGolden[2].workload));
  ASSERT_TRUE(first);
  analyzer.reserve(first.value());
  for (int round = 0; round < 2; ++round) {
    for (const Golden& g : kGolden) {
      const ParsedRequest parsed = parse_analysis_request(request_json(g.workload));
      ASSERT_TRUE(parsed) << g.workload.name << ": " << parsed.error();
      const ImageAnalysis& analysis = analyzer.analyze(parsed.value());
      const std::string text = format_analysis(parsed.value(), analysis, 0.0, -1);
      EXPECT_EQ(fnv1a(text), g.hash) << g.workload.name << " (round " << round << ")";
      EXPECT_EQ(text, format_analysis(parsed.value(), analyze_request(parsed.value()), 0.0, -1))
          << g.workload.name;
    }
  }
}

}  // namespace

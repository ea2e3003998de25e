// The benchmark crowd of bench/sdv, shared by the Google Benchmark program and the generator of
// the same input for `rapteam sdv` (rapteam_sdv_workload), so that the command's elapsed_us and
// the library benchmark measure the same votes: 640 x 480 image, 160 x 160 grid, sigma 10 px,
// 70% of the votes in five clusters of different sizes and 30% anywhere.
#pragma once

#include <algorithm>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <rapteam/sdv/ensemble.hpp>

namespace rapteam::sdv::bench {

inline const ImageGrid kGrid{.width = 640, .height = 480, .cols = 160, .rows = 160};
inline constexpr double kSigma = 10.0;

inline std::vector<Placement> crowd(std::size_t n, unsigned seed = 42) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.0, 640.0), y(0.0, 480.0), u(0.0, 1.0);
  std::normal_distribution<double> spread(0.0, 18.0);
  const Point centres[] = {{120, 100}, {480, 140}, {320, 260}, {200, 400}, {560, 420}};
  const double weights[] = {0.30, 0.20, 0.25, 0.15, 0.10};
  std::vector<Placement> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (u(rng) < 0.3) {
      out.push_back({{x(rng), y(rng)}});
      continue;
    }
    double pick = u(rng);
    std::size_t c = 0;
    while (c < 4 && pick > weights[c]) {
      pick -= weights[c++];
    }
    out.push_back({{std::clamp(centres[c].x + spread(rng), 0.0, 640.0),
                    std::clamp(centres[c].y + spread(rng), 0.0, 480.0)}});
  }
  return out;
}

/// The crowd as the command's JSON input: voter "v<i>" casts vote i at t = i. With `revotes`,
/// every voter first casts an earlier vote elsewhere (the second crowd of the same size), which
/// the later one replaces. Coordinates are printed with 17 significant digits, so the parsed
/// votes are exactly the crowd's.
inline std::string crowd_json(std::size_t n, bool revotes = false) {
  const std::vector<Placement> votes = crowd(n);
  std::string out = R"({"width": 640, "height": 480, "grid": 160, "sigma": 10, "votes": [)";
  char buffer[128];
  bool first = true;
  const auto vote = [&](std::size_t voter, Point at, double t) {
    std::snprintf(buffer, sizeof buffer, R"(%s{"voter":"v%zu","x":%.17g,"y":%.17g,"t":%.17g})",
                  first ? "" : ",", voter, at.x, at.y, t);
    out += buffer;
    first = false;
  };
  if (revotes) {
    const std::vector<Placement> earlier = crowd(n, 7);
    for (std::size_t i = 0; i < n; ++i) {
      vote(i, earlier[i].at, 0.0);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    vote(i, votes[i].at, 1.0 + static_cast<double>(i));
  }
  out += "]}\n";
  return out;
}

}  // namespace rapteam::sdv::bench

#include <algorithm>
#include <cctype>
#include <vector>

#include <rapteam/sdv_cli/vote_json.hpp>

namespace rapteam::sdv_cli {

using nlohmann::json;

json consensus_json(const sdv::Consensus& c, int period) {
  auto regions = json::array();
  std::vector<json> runs(c.regions.size() + 1, json::array());
  for (int r = 0; r < c.rows; ++r) {
    int c0 = 0;
    while (c0 < c.cols) {
      const int label = c.labels[static_cast<std::size_t>(r * c.cols + c0)];
      int c1 = c0;
      while (c1 + 1 < c.cols && c.labels[static_cast<std::size_t>(r * c.cols + c1 + 1)] == label) {
        ++c1;
      }
      if (label > 0 && static_cast<std::size_t>(label) < runs.size()) {
        runs[static_cast<std::size_t>(label)].push_back({r, c0, c1});
      }
      c0 = c1 + 1;
    }
  }
  for (const auto& region : c.regions) {
    regions.push_back({{"label", region.label},
                       {"votes", region.votes},
                       {"area", region.area},
                       {"runs", std::move(runs[static_cast<std::size_t>(region.label)])}});
  }
  return {{"type", "consensus"},
          {"period", period},
          {"cols", c.cols},
          {"rows", c.rows},
          {"regions", std::move(regions)},
          {"majority", c.majority ? json(*c.majority) : json()},
          {"collaboration", c.collaboration}};
}

json ranking_json(const sdv::LeadershipBoard& board, std::size_t keep) {
  auto out = json::array();
  for (const auto& [voter, score] : board.ranking()) {
    if (out.size() >= keep) {
      break;
    }
    out.push_back({{"voter", voter},
                   {"low_pass", score.low_pass},
                   {"moving_average", score.moving_average},
                   {"images", score.images_voted}});
  }
  return out;
}

bool valid_voter_name(const std::string& name) {
  constexpr std::size_t kMaxVoterName = 40;
  if (name.empty() || name.size() > kMaxVoterName) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.';
  });
}

}  // namespace rapteam::sdv_cli

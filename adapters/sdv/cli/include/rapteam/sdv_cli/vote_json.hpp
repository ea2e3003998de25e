// The voting page's messages that every server of it builds alike (interfaces/web-api.md, "The
// voting page"): the consensus regions as runs of grid cells, and the voters ranked by
// leadership score. Used by `rapteam vote` (VoteServer) and by a crowd RAP's proxy
// (`rapteam proxy --crowd-web-port`).
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include <rapteam/sdv/consensus.hpp>
#include <rapteam/sdv/leadership.hpp>

namespace rapteam::sdv_cli {

/// {"type":"consensus","period","cols","rows","regions":[{"label","votes","area","runs":
/// [[row,col0,col1],...]}],"majority":LABEL or null,"collaboration"}.
[[nodiscard]] nlohmann::json consensus_json(const sdv::Consensus& consensus, int period);

/// The first `keep` voters, best first: [{"voter","low_pass","moving_average","images"}].
[[nodiscard]] nlohmann::json ranking_json(const sdv::LeadershipBoard& board, std::size_t keep = 50);

/// A voter's name from a page: 1 to 40 letters, digits, '-', '_' or '.'.
[[nodiscard]] bool valid_voter_name(const std::string& name);

}  // namespace rapteam::sdv_cli

// Numbers voters 0, 1, 2, ... in the order in which they first appear, as the parser reads the
// votes (AnalysisRequest::voter_ids), so that voter replacement needs no table of names
// (docs/sdv.md, "Voter replacement").
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string_view>
#include <vector>

#include "voter_hash.hpp"

namespace rapteam::sdv::detail {

/// An open-addressing table from names to numbers, sized once for the votes to come. `name_of`
/// gives the name of a voter number (the caller keeps the names: the parser's first votel of
/// each voter), so the table holds 4 bytes per slot and a hash per voter.
class VoterNumbering {
 public:
  explicit VoterNumbering(std::size_t votes)
      : slots_(std::bit_ceil(std::max<std::size_t>(2 * votes, 16)), 0), mask_(slots_.size() - 1) {
    hashes_.reserve(votes);
  }

  /// The number of `name`: an earlier voter's, or the next one. `name_of(id)` must return the
  /// name numbered `id` for every id handed out before.
  template <typename NameOf>
  std::uint32_t number(std::string_view name, NameOf name_of) {
    const std::uint64_t h = name_hash(name);
    for (std::size_t at = h & mask_;; at = (at + 1) & mask_) {
      const std::uint32_t entry = slots_[at];
      if (entry == 0) {
        const auto id = static_cast<std::uint32_t>(hashes_.size());
        hashes_.push_back(h);
        slots_[at] = id + 1;
        return id;
      }
      if (hashes_[entry - 1] == h && name_of(entry - 1) == name) {
        return entry - 1;
      }
    }
  }

 private:
  std::vector<std::uint32_t> slots_;   // voter number + 1; 0 is empty; at most half full
  std::vector<std::uint64_t> hashes_;  // per voter number
  std::size_t mask_;
};

}  // namespace rapteam::sdv::detail

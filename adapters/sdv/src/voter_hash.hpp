// The hash of a voter's name that the parser stores per vote (AnalysisRequest::voter_hashes) and
// voter replacement keys on.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>

namespace rapteam::sdv::detail {

/// A 64-bit hash of a voter name, eight bytes at a time (names are short: one or two words).
inline std::uint64_t name_hash(std::string_view name) {
  std::uint64_t h = name.size() * 0x9E3779B97F4A7C15ULL;
  const char* p = name.data();
  std::size_t left = name.size();
  while (left > 0) {
    std::uint64_t w = 0;
    const std::size_t take = left < 8 ? left : 8;
    std::memcpy(&w, p, take);
    h = (h ^ w) * 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 31;
    p += take;
    left -= take;
  }
  h ^= h >> 29;
  h *= 0x94D049BB133111EBULL;
  return h ^ (h >> 32);
}

}  // namespace rapteam::sdv::detail

// A hash that is the same on every machine and in every run (FNV-1a), for the choices every proxy
// must make alike without talking: the tie-breaking rotation of select, and the teammate where
// proxies that instantiate the same plan meet (docs/communication.md). Internal to the runtime.
#pragma once

#include <cstdint>
#include <string_view>

namespace rapteam::proxy::detail {

inline std::uint64_t stable_hash(std::string_view a, std::string_view b) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::string_view text) {
    for (unsigned char c : text) {
      h ^= c;
      h *= 1099511628211ull;
    }
  };
  mix(a);
  mix("/");
  mix(b);
  return h;
}

}  // namespace rapteam::proxy::detail

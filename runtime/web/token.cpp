// Sign-in tokens: generated from the OS's random source, compared without early exit.
#include <random>

#include <rapteam/core/secret_compare.hpp>
#include <rapteam/web/server.hpp>

namespace rapteam::web {

std::string generate_token() {
  std::random_device device;
  static constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  token.reserve(32);
  for (int i = 0; i < 4; ++i) {
    std::uint32_t bits = device();
    for (int j = 0; j < 8; ++j) {
      token.push_back(kHex[bits & 0xFu]);
      bits >>= 4;
    }
  }
  return token;
}

bool tokens_equal(std::string_view a, std::string_view b) {
  return secrets_equal(a, b);
}

std::string query_value(std::string_view target, std::string_view name) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) {
    return {};
  }
  std::string_view query = target.substr(q + 1);
  while (!query.empty()) {
    const auto amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    query = amp == std::string_view::npos ? std::string_view{} : query.substr(amp + 1);
    const auto eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == name) {
      return std::string(pair.substr(eq + 1));
    }
  }
  return {};
}

}  // namespace rapteam::web

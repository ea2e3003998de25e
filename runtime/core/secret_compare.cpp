#include <cstddef>

#include <rapteam/core/secret_compare.hpp>

namespace rapteam {

bool secrets_equal(std::string_view given, std::string_view expected) {
  // Every byte of the longer one is visited whatever the contents.
  const std::size_t n = given.size() > expected.size() ? given.size() : expected.size();
  unsigned char diff = given.size() == expected.size() ? 0 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < given.size() ? static_cast<unsigned char>(given[i]) : 0;
    const unsigned char y = i < expected.size() ? static_cast<unsigned char>(expected[i]) : 0;
    diff = static_cast<unsigned char>(diff | (x ^ y));
  }
  // Keeps the compiler from turning the loop into an early-exit comparison.
  volatile unsigned char result = diff;
  return result == 0;
}

}  // namespace rapteam

// Private to the rescue team: a double as the scenario and roster readers take it back. They read
// xs:decimal, which has no exponent, so the shortest round-trip text ("1e-07", "1.5e+27") has its
// decimal point moved instead ("0.0000001", "1500000000000000000000000000").
#pragma once

#include <cstdlib>
#include <string>

#include <fmt/format.h>

namespace rapteam::rescue_team::detail {

inline std::string decimal_text(double v) {
  std::string text = fmt::format("{}", v);
  const auto e = text.find_first_of("eE");
  if (e == std::string::npos) {
    return text;
  }
  const int exponent = std::atoi(text.c_str() + e + 1);
  std::string sign;
  std::string digits = text.substr(0, e);
  if (!digits.empty() && digits.front() == '-') {
    sign = "-";
    digits.erase(0, 1);
  }
  // digits is "d" or "d.ddd": the point after the first digit, moved by the exponent.
  const auto point = digits.find('.');
  if (point != std::string::npos) {
    digits.erase(point, 1);
  }
  const int before = 1 + exponent;  // digits before the point
  if (before <= 0) {
    return sign + "0." + std::string(static_cast<std::size_t>(-before), '0') + digits;
  }
  if (static_cast<std::size_t>(before) >= digits.size()) {
    return sign + digits + std::string(static_cast<std::size_t>(before) - digits.size(), '0');
  }
  return sign + digits.substr(0, static_cast<std::size_t>(before)) + "." +
         digits.substr(static_cast<std::size_t>(before));
}

}  // namespace rapteam::rescue_team::detail

#include <algorithm>
#include <cctype>
#include <charconv>

#include <fmt/format.h>

#include <rapteam/testing/plan_test_model.hpp>

namespace rapteam::testing {

std::optional<Value> field_value(const std::string& text, const std::string& type) {
  auto as_integer = [&]() -> std::optional<Value> {
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
      return std::nullopt;
    }
    return Value(v);
  };
  auto as_real = [&]() -> std::optional<Value> {
    double v = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
      return std::nullopt;
    }
    return Value(v);
  };
  auto as_bool = [&]() -> std::optional<Value> {
    std::string lower = text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (lower == "true")
      return Value(true);
    if (lower == "false")
      return Value(false);
    return std::nullopt;
  };
  if (type == "string")
    return Value(text);
  if (type == "bool")
    return as_bool();
  if (type == "integer")
    return as_integer();
  if (type == "real")
    return as_real();
  if (auto b = as_bool())
    return b;
  if (auto i = as_integer())
    return i;
  if (auto r = as_real())
    return r;
  return Value(text);
}

bool CountBounds::admits(std::uint64_t n) const {
  return (!exact || n == *exact) && (!min || n >= *min) && (!max || n <= *max);
}

std::string CountBounds::str() const {
  if (exact) {
    return std::to_string(*exact);
  }
  if (min && max) {
    return fmt::format("{}..{}", *min, *max);
  }
  if (min) {
    return fmt::format("at least {}", *min);
  }
  if (max) {
    return fmt::format("at most {}", *max);
  }
  return "any number of";
}

const Written* PlanTestStep::attribute(std::string_view name) const {
  auto it = attributes.find(name);
  return it == attributes.end() ? nullptr : &it->second;
}

std::string PlanTestStep::text(std::string_view name, std::string_view fallback) const {
  const Written* a = attribute(name);
  return a != nullptr ? a->text : std::string(fallback);
}

}  // namespace rapteam::testing

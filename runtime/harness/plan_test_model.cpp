#include <fmt/format.h>

#include <rapteam/testing/plan_test_model.hpp>

namespace rapteam::testing {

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

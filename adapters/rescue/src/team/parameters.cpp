#include <cctype>

#include <rapteam/rescue_team/parameters.hpp>

namespace rapteam::rescue_team {

// Seed 003, Table 3: A performed 28% of the tasks he was given, B 56%, C 32%; A and B scored
// alike, C half as well. Response probabilities follow the percentages; C's decisions are poor.
ChiefProfile chief_a() {
  return {
      .name = "A", .response_probability = 0.28, .response_delay_s = 40.0, .decision_quality = 0.9};
}

ChiefProfile chief_b() {
  return {
      .name = "B", .response_probability = 0.56, .response_delay_s = 30.0, .decision_quality = 0.8};
}

ChiefProfile chief_c() {
  return {
      .name = "C", .response_probability = 0.32, .response_delay_s = 40.0, .decision_quality = 0.3};
}

std::string ChiefSpec::str() const {
  switch (mode) {
    case ChiefMode::Simulated: {
      std::string name = profile.name;
      for (char& c : name) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      }
      return "simulated-" + name;
    }
    case ChiefMode::Terminal:
      return "terminal";
    case ChiefMode::Web:
      return "web";
    case ChiefMode::Autonomous:
      return "autonomous";
    case ChiefMode::None:
      return "none";
  }
  return "?";
}

std::optional<ChiefSpec> ChiefSpec::parse(std::string_view text) {
  if (text == "simulated-a" || text == "a" || text == "A") {
    return ChiefSpec{ChiefMode::Simulated, chief_a()};
  }
  if (text == "simulated-b" || text == "simulated" || text == "b" || text == "B") {
    return ChiefSpec{ChiefMode::Simulated, chief_b()};
  }
  if (text == "simulated-c" || text == "c" || text == "C") {
    return ChiefSpec{ChiefMode::Simulated, chief_c()};
  }
  if (text == "terminal") {
    return ChiefSpec{ChiefMode::Terminal, chief_b()};
  }
  if (text == "web") {
    return ChiefSpec{ChiefMode::Web, chief_b()};
  }
  if (text == "autonomous") {
    return ChiefSpec{ChiefMode::Autonomous, chief_b()};
  }
  if (text == "none") {
    return ChiefSpec{ChiefMode::None, chief_b()};
  }
  return std::nullopt;
}

}  // namespace rapteam::rescue_team

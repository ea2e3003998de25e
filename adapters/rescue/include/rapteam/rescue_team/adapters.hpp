// The rescue team's adapter names and manifests: the units of the city (rescue.brigade,
// rescue.robot, rescue.paramedic) and the fire chief (rescue.chief). Their adapters act in a
// running city, so only a rescue run (TeamRun) can make them: it registers them with makers bound
// to its simulation; a program that only checks or lists rosters registers them without.
#pragma once

#include <string_view>

#include <rapteam/proxy/adapter_registry.hpp>

namespace rapteam::rescue_team {

inline constexpr std::string_view kBrigadeAdapter = "rescue.brigade";
inline constexpr std::string_view kRobotAdapter = "rescue.robot";
inline constexpr std::string_view kParamedicAdapter = "rescue.paramedic";
inline constexpr std::string_view kChiefAdapter = "rescue.chief";

/// How a run makes its RAPs' adapters; a null maker says "only a rescue run makes these" when
/// called (std::logic_error).
struct RescueMakers {
  proxy::AdapterMaker unit;   ///< a brigade, robot or paramedic of the city
  proxy::AdapterMaker chief;  ///< the fire chief
};

/// Registers the four rescue adapters (with their manifests) into `registry`.
void register_adapters(proxy::AdapterRegistry& registry, RescueMakers makers = {});

}  // namespace rapteam::rescue_team

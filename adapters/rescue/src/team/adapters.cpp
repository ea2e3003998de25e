#include <stdexcept>
#include <string>

#include <rapteam/rescue_team/adapters.hpp>

namespace rapteam::rescue_team {

namespace {

proxy::AdapterMaker or_refuse(proxy::AdapterMaker make) {
  if (make) {
    return make;
  }
  return [](const top::RapSpec& spec,
            const std::shared_ptr<const top::Roster>& /*roster*/) -> std::unique_ptr<RapAdapter> {
    throw std::logic_error("RAP '" + spec.id + "': a " + spec.adapter +
                           " adapter acts in a running city; only a rescue run (rapteam run) "
                           "makes one");
  };
}

}  // namespace

void register_adapters(proxy::AdapterRegistry& registry, RescueMakers makers) {
  const auto unit = or_refuse(std::move(makers.unit));
  registry.add(
      {.name = std::string(kBrigadeAdapter),
       .doc = "a fire brigade of the simulated city (rapteam::rescue_team::BrigadeAdapter)",
       .parameters = {}},
      unit);
  registry.add({.name = std::string(kRobotAdapter),
                .doc = "a search robot of the simulated city (rapteam::rescue_team::RobotAdapter)",
                .parameters = {}},
               unit);
  registry.add({.name = std::string(kParamedicAdapter),
                .doc = "a paramedic of the simulated city (rapteam::rescue_team::ParamedicAdapter)",
                .parameters = {}},
               unit);
  registry.add({.name = std::string(kChiefAdapter),
                .doc = "the fire chief: simulated, at a terminal, or his proxy alone",
                .parameters = {{.name = "chief",
                                .default_value = "the scenario's",
                                .doc = "how the chief answers, as the scenario's <Chief> says "
                                       "(for the record: the run reads the scenario)"},
                               {.name = "display",
                                .doc = "where a person chief sees the team (the shipped "
                                       "roster's 'console'; a rescue run uses the terminal)"}}},
               or_refuse(std::move(makers.chief)));
}

}  // namespace rapteam::rescue_team

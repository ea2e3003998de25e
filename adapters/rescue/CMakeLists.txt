# adapters/rescue: the simulated city of seed 003 (a RoboCup-Rescue-like fire, rescue and
# vehicle simulator, rapteam::rescue_sim), the rescue team on top of it (rapteam::rescue_team:
# RAP adapters, the fire chief, the capability model, scenario files, team runs, experiments and
# their SQLite store) and the `rapteam run`, `experiment` and `report` commands.

# rapteam::rescue_sim: a plain, deterministic, step-based simulator with no proxy dependency.
rapteam_add_library(rapteam_rescue_sim ALIAS rapteam::rescue_sim INSTALL
  SOURCES
    src/rng.cpp
    src/fire_state.cpp
    src/names.cpp
    src/scenario.cpp
    src/scenario_validation.cpp
    src/road_graph.cpp
    src/city.cpp
    src/fire_model.cpp
    src/score.cpp
    src/simulation.cpp
    src/simulation_units.cpp
    src/observation.cpp
    src/baseline_controller.cpp
    src/svg_writer.cpp
    src/svg_city_map.cpp
    src/svg_score_plot.cpp)
target_link_libraries(rapteam_rescue_sim PRIVATE rapteam::core)

# rapteam::rescue_team: the team of proxies that fights the disaster (docs/rescue.md). Installed
# with rescue_sim: the two share include/, so its headers are installed anyway and must come
# with their library.
rapteam_add_library(rapteam_rescue_team ALIAS rapteam::rescue_team INSTALL
  SOURCES
    src/team/names.cpp
    src/team/parameters.cpp
    src/team/capability_model.cpp
    src/team/role_journal.cpp
    src/team/unit_adapters.cpp
    src/team/headquarters.cpp
    src/team/simulated_chief.cpp
    src/team/terminal_chief.cpp
    src/team/web_chief.cpp
    src/team/scenario_file.cpp
    src/team/scenario_writer.cpp
    src/team/team_setup.cpp
    src/team/crowd_priority.cpp
    src/team/city_camera.cpp
    src/team/patrol.cpp
    src/team/adapters.cpp
    src/team/team_run.cpp
    src/team/summary_json.cpp
    src/team/run_store.cpp
    src/team/run_record.cpp
    src/team/experiment.cpp
    src/team/experiment_svg.cpp)
target_link_libraries(rapteam_rescue_team
  PUBLIC rapteam::rescue_sim rapteam::runtime rapteam::camera_adapter rapteam::web
  PRIVATE rapteam::sdv_adapter fmt::fmt rapteam::core_sqlite nlohmann_json::nlohmann_json)
# The plans, and the scenario schema, ship inside the library: nothing is looked up on disk.
rapteam_embed_text(rapteam_rescue_team FILE ${PROJECT_SOURCE_DIR}/plans/rescue/fight-fire.xml
                   FUNCTION fight_fire_xml NAMESPACE rapteam::rescue_team::embedded)
rapteam_embed_text(rapteam_rescue_team FILE ${PROJECT_SOURCE_DIR}/plans/rescue/search-building.xml
                   FUNCTION search_building_xml NAMESPACE rapteam::rescue_team::embedded)
rapteam_embed_text(rapteam_rescue_team FILE ${PROJECT_SOURCE_DIR}/plans/rescue/rescue-civilian.xml
                   FUNCTION rescue_civilian_xml NAMESPACE rapteam::rescue_team::embedded)
rapteam_embed_text(rapteam_rescue_team
                   FILE ${PROJECT_SOURCE_DIR}/plans/rescue/determine-priority.xml
                   FUNCTION determine_priority_xml NAMESPACE rapteam::rescue_team::embedded)
rapteam_embed_text(rapteam_rescue_team FILE ${PROJECT_SOURCE_DIR}/plans/rescue/watch-fire.xml
                   FUNCTION watch_fire_xml NAMESPACE rapteam::rescue_team::embedded)
rapteam_embed_text(rapteam_rescue_team
                   FILE ${PROJECT_SOURCE_DIR}/plans/rescue/scenarios/seed-regime.xml
                   FUNCTION seed_regime_xml NAMESPACE rapteam::rescue_team::embedded)
rapteam_embed_text(rapteam_rescue_team FILE ${PROJECT_SOURCE_DIR}/plans/rescue/scenario.xsd
                   FUNCTION scenario_xsd NAMESPACE rapteam::rescue_team::embedded)
# The fire chief's console (issue 15): plain HTML and JS, compiled in beside the server's own pages.
rapteam_embed_web_assets(rapteam_rescue_team FUNCTION chief_pages
  BASE ${CMAKE_CURRENT_SOURCE_DIR}/web FILES chief.html chief.js)
# The installed copy is for editors, beside the plan and roster schemas (RAPTEAM_SCHEMA_DIR).
install(FILES ${PROJECT_SOURCE_DIR}/plans/rescue/scenario.xsd
        DESTINATION ${RAPTEAM_SCHEMA_INSTALL_DIR})

add_library(rapteam_rescue_cli STATIC
  cli/run_command.cpp
  cli/experiment_command.cpp
  cli/report_command.cpp
  cli/cli_support.cpp
  cli/store_run.cpp
  cli/scenario_check.cpp)
target_include_directories(rapteam_rescue_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(rapteam_rescue_cli PUBLIC rapteam::command PRIVATE rapteam::rescue_team fmt::fmt
                                                 nlohmann_json::nlohmann_json)
rapteam_set_compile_options(rapteam_rescue_cli)

# The simulator's side of `rapteam run --processes` (`rapteam sim`): the city and the unit and
# chief adapters, each connected to its proxy in another process as a remote RAP through the C++
# client of the RAP protocol. Used by the rapteam program only; not installed.
add_library(rapteam_rescue_remote STATIC
  src/team/remote/remote_context.cpp
  src/team/remote/sim_driver.cpp)
target_include_directories(rapteam_rescue_remote PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/team/remote)
target_link_libraries(rapteam_rescue_remote PUBLIC rapteam::rescue_team rapteam::rap_client
                                            PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
rapteam_set_compile_options(rapteam_rescue_remote)

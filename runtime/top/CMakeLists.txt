# Layer top: the read-only models of plans and rosters and their loaders.
rapteam_add_library(rapteam_top ALIAS rapteam::top INSTALL SOURCES
  plan_model.cpp
  roster_model.cpp
  schemas.cpp
  plan_reader.cpp
  plan_library_checks.cpp
  plan_loader.cpp
  roster_loader.cpp
  roster_check.cpp
  document_kind.cpp)
target_link_libraries(rapteam_top PUBLIC rapteam::xml PRIVATE fmt::fmt)

# The schemas are compiled into the library, so that loading never depends on where (or whether)
# plans/schema/ is installed.
rapteam_embed_text(rapteam_top FILE ${PROJECT_SOURCE_DIR}/plans/schema/team-plans.xsd
                   FUNCTION team_plans_xsd NAMESPACE rapteam::top::embedded)
rapteam_embed_text(rapteam_top FILE ${PROJECT_SOURCE_DIR}/plans/schema/roster.xsd
                   FUNCTION roster_xsd NAMESPACE rapteam::top::embedded)

# Layer semantics: the proxy's State (state/), Coordination and joint commitments (coordination/),
# role allocation (allocation/) and Adjustable Autonomy (autonomy/), and the Semantics class whose
# methods those rule files define (semantics.hpp is the one index of the rules). The Semantics and
# the ProxyState it changes are internal (internal/, not installed): only the proxy layer sees them,
# and everything else asks a Proxy's queries (rapteam/semantics/views.hpp).
rapteam_add_library(rapteam_semantics ALIAS rapteam::semantics INSTALL SOURCES
  state/blackboard.cpp
  state/interval_set.cpp
  state/plan_instance.cpp
  state/team_context.cpp
  state/team_knowledge.cpp
  coordination/plan_rules.cpp
  coordination/communication_rules.cpp
  coordination/peer_rules.cpp
  coordination/outbox.cpp
  allocation/capability_model.cpp
  allocation/allocation_rules.cpp
  autonomy/autonomy_rules.cpp
  recovery/recovery_rules.cpp
  semantics.cpp
  message_handlers.cpp)
target_link_libraries(rapteam_semantics PUBLIC rapteam::top PRIVATE fmt::fmt)
# Internal headers: for this target and the proxy layer only; never installed.
target_include_directories(rapteam_semantics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/internal)

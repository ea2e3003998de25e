# Plan semantics on the deterministic in-process transport, through the public fixture.
rapteam_add_test(plan_semantics_tests
  SOURCES
    instantiation_test.cpp
    subplan_test.cpp
    termination_test.cpp
    allocation_test.cpp
    allocation_offers_test.cpp
    autonomy_test.cpp
    constraints_test.cpp
    determinism_test.cpp
    communication_test.cpp
    priority_test.cpp
    proxy_test.cpp
    allocation_experts_test.cpp
    peer_failure_test.cpp
    message_economy_test.cpp
  LIBS rapteam::testing)

# The adapter registry and its manifests (and the harness built through it).
rapteam_add_test(adapter_registry_tests SOURCES adapter_registry_test.cpp LIBS rapteam::testing)

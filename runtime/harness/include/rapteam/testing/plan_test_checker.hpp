// Checking a loaded plan-test file against the roster and plans it runs with, before anything
// runs: every RAP a step names (Rap, Proxy, From, To, Id, Partition's Raps) is in the roster; every
// Plan is a template's instance with exactly its inputs bound, sorted as every proxy names it
// ("Rescue[building=b7,floor=2]"); every Role is a label of that plan; every message type and
// Template exists; <Assign>, <Drop> and <Decide> come from an allocation expert and <Assign> goes
// to a RAP of the roster. Each mistake is a diagnostic at the attribute that holds it, with the
// nearest known name suggested ("did you mean 'brigade-1'?").
#pragma once

#include <vector>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/testing/plan_test_model.hpp>
#include <rapteam/top/plan_model.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::testing {

std::vector<Diagnostic> check_plan_tests(const PlanTestSuite& suite, const top::PlanLibrary& plans,
                                         const top::Roster& roster);

}  // namespace rapteam::testing

// Loading Team-Oriented Programs and rosters from XML. Each file is parsed with Xerces-C, validated
// against its XSD (plans/schema/, embedded in the library so no path lookup is needed), then
// checked for semantic mistakes. Every error is reported as FILE:LINE:COL and the file is rejected
// whole; nothing here aborts or crashes on bad input, whatever its size or content.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <rapteam/core/diagnostic.hpp>
#include <rapteam/top/plan_model.hpp>
#include <rapteam/top/roster_model.hpp>

namespace rapteam::top {

/// Loads plan templates from files (each holding one <TeamPlanTemplate> or a <TeamPlans> of
/// several) into one library. Duplicate plan names, unknown sub-plans, sub-plan cycles, bad role
/// labels in constraints and mismatched input keys are errors. A file named twice is read once.
/// The language and its checks: docs/top-language.md.
Loaded<PlanLibrary> load_plans(const std::vector<std::filesystem::path>& files);

/// The same from text; `name` stands for the file name in diagnostics.
Loaded<PlanLibrary> load_plans_from_text(std::string_view xml, std::string_view name = "<inline>");

/// Loads a roster (<Roster>, plans/schema/roster.xsd; docs/roster.md).
Loaded<Roster> load_roster(const std::filesystem::path& file);
Loaded<Roster> load_roster_from_text(std::string_view xml, std::string_view name = "<inline>");

/// Checks plans against the roster they will run with: every plan's team exists, and every role
/// can be filled by at least one RAP of that team. Diagnostics point into the plan files.
std::vector<Diagnostic> check_plans_against_roster(const PlanLibrary& plans, const Roster& roster);

/// Warnings (Diagnostic::Severity::Warning), never errors: each capability a RAP of the roster
/// lists that no role of any plan needs, once per capability at its first <Capability>, with a
/// did-you-mean against the capabilities the plans do need (a misspelling on either side leaves
/// a role nobody can fill).
std::vector<Diagnostic> check_capabilities_used(const PlanLibrary& plans, const Roster& roster);

/// What kind of document a file holds, from its root element, without validating it (nor reading
/// more than the start of a large file): <TeamPlanTemplate> or <TeamPlans> are Plans, <Roster> a
/// Roster, <PlanTests> PlanTests; a file that starts like XML with any other root element is
/// Other (a component's document, such as the rescue component's <Scenario>, or a mistake); a
/// file that cannot be read or does not start like XML is Unknown.
enum class DocumentKind { Plans, Roster, PlanTests, Other, Unknown };
DocumentKind sniff_document_kind(const std::filesystem::path& file);

/// The plan files `named` stands for: a file as it is; a folder by its *.xml files that are plan
/// libraries (sniff_document_kind), in name order. What --plans FILE|DIR means in every command.
std::vector<std::filesystem::path> plan_files(const std::vector<std::filesystem::path>& named);

}  // namespace rapteam::top

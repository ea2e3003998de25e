// Private to runtime/xml: turning what Xerces reported (and where) into diagnostics that name the
// element or attribute at fault, what was found, what was expected, and the likely intended name.
#pragma once

#include <string>
#include <vector>

#include <rapteam/core/diagnostic.hpp>

#include "tree_builder.hpp"

namespace rapteam::xml::detail {

/// Every diagnostic for a parse, sorted by position. Errors Xerces reported that the schema rules
/// can explain are replaced by that explanation; the rest keep Xerces' words. Blank text inside an
/// element that takes none is forgiven (Xerces reports it; plan authors indent their files).
std::vector<rapteam::Diagnostic> explain(const TreeBuilder& built, const Schema::Impl* schema,
                                     const Limits& limits);

/// "X", "X or Y", "one of X, Y, Z".
std::string list_of(const std::vector<std::string>& names);

}  // namespace rapteam::xml::detail

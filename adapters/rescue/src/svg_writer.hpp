#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include <rapteam/core/xml_escape.hpp>

// Small helpers shared by the SVG writers (private to the library).

namespace rapteam::rescue::svg {

/// Text escaped for SVG text and attribute values (rapteam::xml_escape).
using rapteam::xml_escape;

/// A number with at most `decimals` decimals and no trailing zeros: SVG files stay small and
/// identical for identical runs.
std::string num(double value, int decimals = 2);

/// The XML declaration and the opening <svg> element of a width x height document.
void begin_document(std::ostream& out, double width, double height);
/// The closing </svg>.
void end_document(std::ostream& out);

}  // namespace rapteam::rescue::svg

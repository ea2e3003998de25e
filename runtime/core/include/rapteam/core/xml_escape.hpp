// Text made safe for XML: the one escaper every writer of XML or SVG uses (scenario files, maps,
// plots, decision pictures), so that a name reads back the same wherever it was written.
#pragma once

#include <string>
#include <string_view>

namespace rapteam {

/// `text` with & < > " ' written as entities, fit for element text and for attribute values in
/// either kind of quotes. Control characters other than tab, line feed and carriage return are
/// dropped: XML 1.0 does not allow them, even as character references.
std::string xml_escape(std::string_view text);

}  // namespace rapteam

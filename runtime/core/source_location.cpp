#include <rapteam/core/source_location.hpp>

#include <fmt/format.h>

namespace rapteam {

std::string SourceLocation::str() const { return fmt::format("{}:{}:{}", file, line, column); }

}  // namespace rapteam

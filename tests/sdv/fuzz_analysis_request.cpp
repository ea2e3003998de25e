// Fuzz target for the JSON input of `rapteam sdv`: parsing must never crash, and whatever parses
// must analyse without throwing (small grids only, to keep each input fast).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include <rapteam/sdv/json_format.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const rapteam::sdv::ParsedRequest parsed = rapteam::sdv::parse_analysis_request(text);
  if (!parsed) {
    if (parsed.error().empty()) {
      std::abort();  // a rejection must say why
    }
    return 0;
  }
  const auto& request = parsed.value();
  if (request.grid.cells() * request.grid.subcell * request.grid.subcell <= 256 * 256 &&
      request.votes.size() <= 10000) {
    const rapteam::sdv::ImageAnalysis analysis = rapteam::sdv::analyze_request(request);
    (void)rapteam::sdv::format_analysis(request, analysis, 0.0);
  }
  return 0;
}

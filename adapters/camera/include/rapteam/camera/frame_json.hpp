// The JSON form of a frame-selection problem and its answer, as `rapteam frame` reads and prints
// them (docs/frame-selection.md has the format with an example).
//
//   in:  {"w": W, "h": H, "zmin": Z0, "zmax": Z1, "kx": 4, "ky": 3, "eps": 0.1,
//         "algorithm": "bnb" | "lattice", "requests": [{"polygon": [[x, y], ...], "z": Zi}, ...]}
//   out: {"frame": [x, y, z], "satisfaction": S, "evaluated": E, "lattice_points": L,
//         "elapsed_us": U}
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <rapteam/camera/checked.hpp>
#include <rapteam/camera/frame_selection.hpp>
#include <rapteam/camera/problem.hpp>

namespace rapteam::camera {

/// Largest problem text parse_frame_query accepts (and `rapteam frame` reads): some 500,000
/// polygon vertices, far beyond a camera's requests; the worst-case memory of an input this size
/// is in docs/frame-selection.md, "Memory budget".
inline constexpr std::size_t kMaxQueryBytes = std::size_t{16} << 20;

struct FrameQuery {
  Problem problem;
  SearchOptions options;  // epsilon and algorithm from the file, the rest defaults
};

/// Parses and checks a problem. kx, ky, eps and algorithm are optional (4, 3, 0.1, "bnb"); every
/// other field is required, and unknown fields are errors (a misspelt "esp" must not silently
/// become the default). The error names the field by its JSON path, e.g.
/// "requests[2].polygon: polygon is self-intersecting: ...". A text longer than kMaxQueryBytes is
/// refused before it is parsed.
Checked<FrameQuery> parse_frame_query(std::string_view json);

/// The answer line: frame, exact satisfaction, frames evaluated, lattice size, search time.
std::string format_frame_answer(const SearchResult& result, std::uint64_t elapsed_us);

/// A polygon as JSON, [[x, y], ...], and back (the store keeps polygons in this form).
std::string polygon_to_json(const Polygon& polygon);
Checked<Polygon> polygon_from_json(std::string_view json);

}  // namespace rapteam::camera

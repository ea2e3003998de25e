// The per-vote part of a full recomputation (Ensemble::assign): each position's fine bin, in a
// translation unit of its own that is built, on x86-64 with GCC, once per instruction set
// (AVX2, SSE2) with the wider picked at run time, like the convolution. The bins are
// those of CellLocator exactly: the same product x * (fine cells per unit), truncated, clamped.
#pragma once

#include <cstddef>
#include <cstdint>

#include <rapteam/sdv/image_grid.hpp>

namespace rapteam::sdv::detail {

/// What fine_bins() needs of the grid.
struct BinScale {
  double width, height;           ///< the closed image [0, width] x [0, height]
  double per_unit_x, per_unit_y;  ///< ImageGrid::fine_per_unit_x(), _y()
  int fine_cols, fine_rows;
};

/// Writes bins[i] = the row-major fine bin of points[i] for i = 0, 1, ... up to the first point
/// that is not on the closed image, and returns that point's index (n when all are on it); the
/// bins of the points from there on are unspecified. Bin must hold fine_cols * fine_rows - 1.
std::size_t fine_bins(const Point* points, std::size_t n, const BinScale& scale,
                      std::uint16_t* bins);
std::size_t fine_bins(const Point* points, std::size_t n, const BinScale& scale,
                      std::uint32_t* bins);

/// histogram[bins[i]] += 1 for i in [0, n).
void count_bins(const std::uint16_t* bins, std::size_t n, std::uint32_t* histogram);

}  // namespace rapteam::sdv::detail

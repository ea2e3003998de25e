// Satisfaction of every lattice frame of one zoom layer at once.
//
// For a fixed frame size z every request has a fixed weight c_i = min(z_i / z, 1) / Area(T_i), so
// s(c) of eq. (4) is the integral over the frame's rectangle of the weighted density
// sum_i c_i 1[T_i]. With G(X, Y) the integral of that density below and left of (X, Y), the
// rectangle's integral is G at its four corners by inclusion-exclusion. The corners of all frames
// of the layer lie on a grid of 2 x (lattice columns) vertical and 2 x (lattice rows) horizontal
// lines (each centre +- half the frame size), so the layer needs G only on that grid. G there is
// the two-dimensional prefix sum of the exact mass of the density in each grid cell, and the mass
// of a polygon in every cell follows from a walk along its edges: each piece of an edge inside a
// cell adds the area between it and the cell's right side, and a "cover" (signed height) that every
// cell further right receives in full (the scan-line accumulation of exact-area font rasterizers).
// So a request costs time in proportion to the cells its boundary crosses, not to its area, and the
// whole layer costs O(grid + boundary crossings) instead of O(lattice points x requests).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "prepared_requests.hpp"

namespace rapteam::camera::detail {

/// std::upper_bound over an ascending list of grid lines in O(1) expected: a bucket table over the
/// lines' span gives a start next to the answer, which a short walk makes exact, so the result is
/// always that of std::upper_bound. Every edge of every request looks up two lines per layer.
class LineIndex {
 public:
  /// `lines` (non-empty, ascending) must outlive the index and stay unchanged.
  void build(const std::vector<double>& lines);
  /// The index of the first line > v, or the number of lines.
  std::size_t upper_bound(double v) const {
    double u = (v - origin_) * scale_;
    u = u > 0 ? u : 0;  // NaN and negatives go to bucket 0; the walk below fixes the rest
    const auto last = static_cast<double>(first_.size() - 1);
    std::size_t j = first_[static_cast<std::size_t>(u < last ? u : last)];
    while (j < n_ && lines_[j] <= v) {
      ++j;
    }
    while (j > 0 && lines_[j - 1] > v) {
      --j;
    }
    return j;
  }

 private:
  const double* lines_ = nullptr;
  std::size_t n_ = 0;
  double origin_ = 0, scale_ = 0;
  std::vector<std::uint32_t> first_;
};

class LayerRaster {
 public:
  /// Lays out the corner grid for frames of half-size (half_w, half_h) centred on xs[p] x ys[q]
  /// for p in `ps` and q in `qs` (ascending, non-empty lists of lattice indices), and sizes the
  /// buffers. Only the lines of those centres are in the grid: a layer whose frames to evaluate
  /// sit in a few clusters costs the clusters, not the box around them.
  void reset(const std::vector<double>& xs, const std::vector<std::uint32_t>& ps,
             const std::vector<double>& ys, const std::vector<std::uint32_t>& qs, double half_w,
             double half_h);

  /// The area the grid spans; requests outside it contribute nothing to any frame of the layer.
  double x_begin() const { return x_lines_.front(); }
  double x_end() const { return x_lines_.back(); }
  double y_begin() const { return y_lines_.front(); }
  double y_end() const { return y_lines_.back(); }
  std::size_t cells() const { return (x_lines_.size() - 1) * (y_lines_.size() - 1); }
  /// A typical cell side, to estimate how many cells an edge crosses.
  double typical_cell_size() const;

  /// Zeroes the grid; call before adding requests. Cheap: integrate() leaves it zero.
  void clear();
  /// Adds `weight` times request i's mass to the cells.
  void add_request(const PreparedRequests& requests, std::size_t i, double weight);
  /// Turns cell masses into the prefix sums G, leaving the cells zero for the next layer; call
  /// after the last add_request.
  void integrate();

  /// s at lattice centre (xs[p], ys[q]) of the layer; p in ps and q in qs of reset().
  double value(std::size_t p, std::size_t q) const {
    const std::size_t nx = x_lines_.size();
    const std::size_t lx = lo_x_[slot_x_[p]], hx = hi_x_[slot_x_[p]];
    const std::size_t ly = lo_y_[slot_y_[q]], hy = hi_y_[slot_y_[q]];
    return (g_[hy * nx + hx] - g_[ly * nx + hx]) - (g_[hy * nx + lx] - g_[ly * nx + lx]);
  }

 private:
  void add_edge(double ax, double ay, double bx, double by, double weight);

  std::vector<double> x_lines_, y_lines_;
  std::vector<std::uint32_t> lo_x_, hi_x_, lo_y_, hi_y_;  // per listed centre: its two lines
  std::vector<std::uint32_t> slot_x_, slot_y_;            // lattice index -> place in the list
  std::vector<double> partial_;  // (ny - 1) x (nx - 1): area between edge pieces and cell's right
  std::vector<double> cover_;    // (ny - 1) x nx: signed height received by cells from column j on
  std::vector<double> g_;        // ny x nx prefix sums: G row k, column j
  LineIndex x_index_, y_index_;  // std::upper_bound over x_lines_ / y_lines_
  bool dirty_ = false;           // partial_ or cover_ hold requests not yet integrated
};

}  // namespace rapteam::camera::detail

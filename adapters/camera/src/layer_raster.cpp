#include "layer_raster.hpp"

#include <algorithm>
#include <cassert>

namespace rapteam::camera::detail {
namespace {

// Merges the ascending sequences centre - half and centre + half into one ascending list of
// lines, recording for every listed centre the index of its low and its high line.
void merge_lines(const std::vector<double>& centres, const std::vector<std::uint32_t>& list,
                 double half, std::vector<double>& lines, std::vector<std::uint32_t>& lo,
                 std::vector<std::uint32_t>& hi, std::vector<std::uint32_t>& slot) {
  const std::size_t n = list.size();
  lines.clear();
  lo.assign(n, 0);
  hi.assign(n, 0);
  slot.resize(centres.size());
  for (std::size_t i = 0; i < n; ++i) {
    slot[list[i]] = static_cast<std::uint32_t>(i);
  }
  std::size_t a = 0, b = 0;
  while (a < n || b < n) {
    const double low = a < n ? centres[list[a]] - half : 0;
    const double high = b < n ? centres[list[b]] + half : 0;
    const bool take_low = a < n && (b >= n || low <= high);
    const double value = take_low ? low : high;
    if (lines.empty() || lines.back() != value) {
      lines.push_back(value);
    }
    const auto index = static_cast<std::uint32_t>(lines.size() - 1);
    if (take_low) {
      lo[a++] = index;
    } else {
      hi[b++] = index;
    }
  }
}

}  // namespace

void LineIndex::build(const std::vector<double>& lines) {
  lines_ = lines.data();
  n_ = lines.size();
  origin_ = lines.front();
  const double span = lines.back() - lines.front();
  const std::size_t buckets = std::max<std::size_t>(1, n_);
  scale_ = span > 0 ? static_cast<double>(buckets) / span : 0.0;
  first_.assign(buckets + 1, 0U);
  if (scale_ == 0.0) {
    return;  // one line, or all at one place: every look-up walks from the start
  }
  // first_[b]: the first line strictly above bucket b's left end (upper_bound of it). Only a
  // start for the walk in upper_bound(), so rounding here cannot make a look-up wrong.
  std::size_t j = 0;
  for (std::size_t b = 0; b <= buckets; ++b) {
    const double left = origin_ + static_cast<double>(b) / scale_;
    while (j < n_ && lines_[j] <= left) {
      ++j;
    }
    first_[b] = static_cast<std::uint32_t>(j);
  }
}

void LayerRaster::reset(const std::vector<double>& xs, const std::vector<std::uint32_t>& ps,
                        const std::vector<double>& ys, const std::vector<std::uint32_t>& qs,
                        double half_w, double half_h) {
  clear();  // all zero before the buffers take their new shape; zeros in any shape are zeros
  merge_lines(xs, ps, half_w, x_lines_, lo_x_, hi_x_, slot_x_);
  merge_lines(ys, qs, half_h, y_lines_, lo_y_, hi_y_, slot_y_);
  x_index_.build(x_lines_);
  y_index_.build(y_lines_);
  const std::size_t nx = x_lines_.size();
  const std::size_t ny = y_lines_.size();
  // Grown, never shrunk: a vector shrunk and grown again zero-fills the regrown part, and layer
  // shapes go up and down all through a search. Cells beyond the shape in use are zero anyway
  // (integrate() zeroes every cell of its shape), and g_ is written before it is read.
  auto grow = [](std::vector<double>& v, std::size_t n) {
    if (v.size() < n) {
      v.resize(n);
    }
  };
  grow(partial_, (ny - 1) * (nx - 1));
  grow(cover_, (ny - 1) * nx);
  grow(g_, ny * nx);
  std::fill(g_.begin(), g_.begin() + static_cast<std::ptrdiff_t>(nx), 0.0);  // row 0: nothing below
}

double LayerRaster::typical_cell_size() const {
  // Typical rather than smallest: the two interleaved line sets make some cells very thin.
  const double w = (x_lines_.back() - x_lines_.front()) / static_cast<double>(x_lines_.size());
  const double h = (y_lines_.back() - y_lines_.front()) / static_cast<double>(y_lines_.size());
  return std::max(std::min(w, h), 1e-300);
}

void LayerRaster::clear() {
  // integrate() leaves both buffers zero as it reads them, so a whole pass over them is needed
  // only after requests were added and never integrated.
  if (dirty_) {
    std::fill(partial_.begin(), partial_.end(), 0.0);
    std::fill(cover_.begin(), cover_.end(), 0.0);
    dirty_ = false;
  }
}

void LayerRaster::add_request(const PreparedRequests& r, std::size_t i, double weight) {
  dirty_ = true;
  const std::uint32_t begin = r.first[i], end = r.first[i + 1];
  for (std::uint32_t v = begin; v < end; ++v) {
    const std::uint32_t w = v + 1 < end ? v + 1 : begin;
    add_edge(r.vx[v], r.vy[v], r.vx[w], r.vy[w], weight);
  }
}

// The polygon is counter-clockwise, so a point is inside exactly when the edges that cross its
// horizontal line to its left sum to one, counting a downward edge +1 and an upward edge -1. An
// edge piece inside cell (k, j) therefore adds sign * dy * (X[j+1] - mean x of the piece) to that
// cell and sign * dy * width to every cell right of it; the latter is kept as a cover added at
// column j + 1 and spread along the row by integrate_rows. The walk goes upward along the edge,
// crossing row and column lines in order, so each crossed cell costs O(1).
void LayerRaster::add_edge(double ax, double ay, double bx, double by, double weight) {
  if (ay == by) {
    return;  // horizontal edges bound no horizontal line's crossing count
  }
  double sign = -weight;  // upward edge
  if (ay > by) {
    std::swap(ax, bx);
    std::swap(ay, by);
    sign = weight;
  }
  const double* Y = y_lines_.data();
  const double* X = x_lines_.data();
  const std::size_t nx = x_lines_.size();
  const std::size_t ny = y_lines_.size();
  const double y_lo = std::max(ay, Y[0]);
  const double y_hi = std::min(by, Y[ny - 1]);
  if (!(y_lo < y_hi)) {
    return;
  }
  const double dxdy = (bx - ax) / (by - ay);
  const double dydx = bx != ax ? (by - ay) / (bx - ax) : 0;
  auto x_at = [&](double y) { return y == by ? bx : (y == ay ? ax : ax + (y - ay) * dxdy); };

  // Row: Y[k] <= y < Y[k+1]. Column: X[j] <= x < X[j+1], with j = -1 left of the grid and nx - 1
  // right of it (j is kept shifted by one so that it stays unsigned).
  std::size_t k = std::min(y_index_.upper_bound(y_lo), ny - 1) - 1;
  double y = y_lo;
  double x = x_at(y);
  std::size_t js = x_index_.upper_bound(x);  // j + 1

  double* partial_row = &partial_[k * (nx - 1)];
  double* cover_row = &cover_[k * nx];
  auto emit = [&](double y_from, double y_to, double x_from, double x_to) {
    const double dy = y_to - y_from;
    if (!(dy > 0)) {
      return;
    }
    if (js == 0) {
      cover_row[0] += sign * dy;  // left of the grid: the whole row receives it
    } else if (js < nx) {
      const std::size_t j = js - 1;
      const double mean = std::clamp(0.5 * (x_from + x_to), X[j], X[j + 1]);
      partial_row[j] += sign * dy * (X[j + 1] - mean);
      cover_row[j + 1] += sign * dy;
    }  // right of the grid: no frame of the layer sees it
  };

  while (true) {
    const double y_row_end = std::min(Y[k + 1], y_hi);
    const double x_row_end = x_at(y_row_end);
    if (dxdy > 0) {
      while (js < nx && X[js] < x_row_end) {
        const double yc = std::clamp(ay + (X[js] - ax) * dydx, y, y_row_end);
        emit(y, yc, x, X[js]);
        y = yc;
        x = X[js];
        ++js;
      }
    } else if (dxdy < 0) {
      while (js > 0 && X[js - 1] > x_row_end) {
        const double yc = std::clamp(ay + (X[js - 1] - ax) * dydx, y, y_row_end);
        emit(y, yc, x, X[js - 1]);
        y = yc;
        x = X[js - 1];
        --js;
      }
    }
    emit(y, y_row_end, x, x_row_end);
    if (y_row_end >= y_hi) {
      break;
    }
    y = y_row_end;
    x = x_row_end;
    ++k;
    partial_row += nx - 1;
    cover_row += nx;
  }
}

void LayerRaster::integrate() {
  const std::size_t nx = x_lines_.size();
  const std::size_t ny = y_lines_.size();
  const double* X = x_lines_.data();
  for (std::size_t k = 0; k + 1 < ny; ++k) {
    double* partial_row = &partial_[k * (nx - 1)];
    double* cover_row = &cover_[k * nx];
    const double* below = &g_[k * nx];
    double* g_row = &g_[(k + 1) * nx];
    double cover = 0, running = 0;
    g_row[0] = 0;
    // Each value is zeroed once read, which leaves the buffers ready for the next layer without
    // a separate pass over them (they are the raster's largest memory).
    for (std::size_t j = 0; j + 1 < nx; ++j) {
      cover += cover_row[j];
      running += partial_row[j] + cover * (X[j + 1] - X[j]);
      g_row[j + 1] = below[j + 1] + running;
      cover_row[j] = 0;
      partial_row[j] = 0;
    }
    cover_row[nx - 1] = 0;  // written by edges at the grid's right end, never read
  }
  dirty_ = false;
}

}  // namespace rapteam::camera::detail

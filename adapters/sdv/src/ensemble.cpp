#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <rapteam/sdv/ensemble.hpp>

#include "binning.hpp"
#include "convolution.hpp"
#include "kernel.hpp"

namespace rapteam::sdv {

namespace {

std::string off_image(Point p, const ImageGrid& grid) {
  return "votel (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
         ") is outside the voting image [0, " + std::to_string(grid.width) + "] x [0, " +
         std::to_string(grid.height) + "]";
}

}  // namespace

namespace {

void check_options(const KernelOptions& options) {
  if (!(options.support_sigmas > 0.0) || !(options.support_sigmas <= 64.0)) {
    throw std::invalid_argument("support_sigmas must be in (0, 64]");
  }
  if (options.quadrature_points < 1 || options.quadrature_points > 64) {
    throw std::invalid_argument("quadrature_points must be 1 to 64");
  }
}

}  // namespace

Ensemble::Ensemble(const ImageGrid& grid, const Covariance& default_covariance,
                   KernelOptions options)
    : grid_(grid), options_(options) {
  validate(grid_);
  check_options(options_);
  mass_.assign(static_cast<std::size_t>(grid_.cells()), 0.0);
  counts_.assign(static_cast<std::size_t>(grid_.cells()), 0);
  if (kernel(default_covariance) != default_kernel) {
    throw std::logic_error("the default kernel must be kernel 0");
  }
}

void Ensemble::reset(const ImageGrid& grid, const Covariance& default_covariance,
                     KernelOptions options) {
  // Everything kernel() would refuse is checked, and the kernel built, before anything changes.
  validate(grid);
  check_options(options);
  if (const std::string problem =
          covariance_problem(default_covariance, std::max(grid.width, grid.height));
      !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  if (detail::kernel_table_bytes(grid, default_covariance, options) > kMaxShapeBytes) {
    throw std::invalid_argument(
        "the default interest-function shape's tables would take more than " +
        std::to_string(kMaxShapeBytes >> 20) + " MiB");
  }
  auto k = std::make_unique<detail::Kernel>(grid, default_covariance, options);
  grid_ = grid;
  options_ = options;
  kernels_.clear();
  by_covariance_.clear();
  shape_bytes_ = k->table_bytes();
  kernels_.push_back(std::move(k));
  by_covariance_.emplace(
      std::make_tuple(default_covariance.xx, default_covariance.xy, default_covariance.yy),
      default_kernel);
  votes_ = 0;
  assigned_ = 0;
  mass_.assign(static_cast<std::size_t>(grid_.cells()), 0.0);
  counts_.assign(static_cast<std::size_t>(grid_.cells()), 0);
}

void Ensemble::reserve(std::size_t votels) {
  const int s = grid_.subcell;
  const std::size_t fine = static_cast<std::size_t>(grid_.cells()) * s * s;
  fine_counts_.assign(fine, 0);
  // Written here so that the pages are faulted in; assign() overwrites every entry it reads.
  if (fine <= (std::size_t{1} << 16)) {
    if (narrow_capacity_ < votels) {
      narrow_fine_of_.reset(new std::uint16_t[votels]);
      narrow_capacity_ = votels;
    }
    std::fill_n(narrow_fine_of_.get(), narrow_capacity_, std::uint16_t{0});
  } else {
    if (fine_of_capacity_ < votels) {
      fine_of_.reset(new std::uint32_t[votels]);
      fine_of_capacity_ = votels;
    }
    std::fill_n(fine_of_.get(), fine_of_capacity_, std::uint32_t{0});
  }
  // The convolution's rows for the default kernel (convolve_separable's sizes), when assign()
  // would bin and convolve that many votels rather than add one patch each (its rule below):
  // otherwise it never allocates them, and on a fine grid they are tens of megabytes.
  const detail::Kernel& k = *kernels_[default_kernel];
  const double rows = static_cast<double>(grid_.rows) * s;
  if (!k.separable() || static_cast<double>(votels) * k.width() * k.height() <=
                            rows * s * grid_.cols * k.width() + rows * grid_.cols * k.height()) {
    return;
  }
  constexpr int kBlock = detail::kConvolutionBlock;
  const int fine_rows = grid_.rows * s;
  const int padded_cols = (grid_.cols + kBlock - 1) / kBlock * kBlock;
  row_used_.assign(static_cast<std::size_t>(fine_rows), 0);
  inv_norm_x_.assign(static_cast<std::size_t>(grid_.cols) * s, 0.0);
  fine_weights_.assign(static_cast<std::size_t>(padded_cols + 2 * k.radius_x()), 0.0);
  pass_x_.assign(static_cast<std::size_t>(fine_rows) * padded_cols, 0.0);
  coefficients_.reserve(static_cast<std::size_t>(k.height()) * s);
}

Ensemble::~Ensemble() = default;
Ensemble::Ensemble(Ensemble&&) noexcept = default;
Ensemble& Ensemble::operator=(Ensemble&&) noexcept = default;

KernelId Ensemble::kernel(const Covariance& covariance) {
  const auto key = std::make_tuple(covariance.xx, covariance.xy, covariance.yy);
  if (const auto found = by_covariance_.find(key); found != by_covariance_.end()) {
    return found->second;
  }
  if (const std::string problem =
          covariance_problem(covariance, std::max(grid_.width, grid_.height));
      !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  if (by_covariance_.size() >= kMaxShapes) {
    throw std::invalid_argument("more than " + std::to_string(kMaxShapes) +
                                " distinct interest-function shapes (sigma or covariance values) "
                                "at once; give voters fewer distinct shapes");
  }
  if (const std::size_t bytes = detail::kernel_table_bytes(grid_, covariance, options_);
      bytes > kMaxShapeBytes - shape_bytes_) {
    throw std::invalid_argument(
        "the interest-function shapes' tables would take more than " +
        std::to_string(kMaxShapeBytes >> 20) +
        " MiB together; give voters fewer distinct shapes, or use a coarser grid or subcell");
  }
  const auto id = static_cast<KernelId>(kernels_.size());
  kernels_.push_back(std::make_unique<detail::Kernel>(grid_, covariance, options_));
  by_covariance_.emplace(key, id);
  shape_bytes_ += kernels_.back()->table_bytes();
  return id;
}

const Covariance& Ensemble::covariance(KernelId kernel) const {
  return kernel_ref(kernel).covariance();
}

detail::Kernel& Ensemble::kernel_ref(KernelId id) const {
  if (id >= kernels_.size() || !kernels_[id]) {
    throw std::invalid_argument("unknown kernel id " + std::to_string(id));
  }
  return *kernels_[id];
}

void Ensemble::release_if_unused(KernelId id) {
  // The default kernel stays; others go when no votel uses them, so that a stream of votels with
  // ever new covariances does not keep every shape alive.
  if (id == default_kernel || kernels_[id]->users != 0) {
    return;
  }
  const Covariance& c = kernels_[id]->covariance();
  by_covariance_.erase(std::make_tuple(c.xx, c.xy, c.yy));
  shape_bytes_ -= kernels_[id]->table_bytes();
  kernels_[id].reset();
}

void Ensemble::place(Placement votel, double sign) {
  if (!grid_.contains(votel.at)) {
    throw std::invalid_argument(off_image(votel.at, grid_));
  }
  detail::Kernel& k = kernel_ref(votel.kernel);
  const int fx = grid_.fine_col_of(votel.at.x);
  const int fy = grid_.fine_row_of(votel.at.y);
  const int cell = grid_.cell_of(votel.at);
  if (sign < 0 && (counts_[cell] == 0 || k.users == 0)) {
    throw std::invalid_argument("remove: no votel was added at this cell with this kernel");
  }
  k.splat(mass_.data(), fx, fy, sign * k.inv_norm(fx, fy));
  assigned_ = 0;
  counts_[cell] += sign > 0 ? 1 : -1;
  if (sign > 0) {
    ++k.users;
    ++votes_;
  } else {
    --k.users;
    --votes_;
  }
}

void Ensemble::add(Placement votel) {
  place(votel, +1.0);
}

void Ensemble::remove(Placement votel) {
  place(votel, -1.0);
  if (votes_ == 0) {
    // Start the next image from exact zeros rather than from rounding residue.
    std::fill(mass_.begin(), mass_.end(), 0.0);
  }
  release_if_unused(votel.kernel);
}

void Ensemble::move(Placement from, Placement to) {
  // Add first: if `to` uses the kernel only `from` used, removing first would free it.
  add(to);
  try {
    remove(from);
  } catch (...) {
    remove(to);
    throw;
  }
}

void Ensemble::clear() {
  reset_votes();
  for (std::size_t id = 0; id < kernels_.size(); ++id) {
    if (kernels_[id]) {
      kernels_[id]->users = 0;
      release_if_unused(static_cast<KernelId>(id));
    }
  }
}

void Ensemble::reset_votes() {
  // With no votel the grid is exactly zero already (remove() restores exact zeros when the last
  // votel goes, and nothing else leaves the grid non-zero without a votel).
  if (votes_ != 0) {
    std::fill(mass_.begin(), mass_.end(), 0.0);
    std::fill(counts_.begin(), counts_.end(), 0);
  }
  votes_ = 0;
  assigned_ = 0;
}

void Ensemble::assign(std::span<const Placement> votels) {
  assign_votels<false>(
      votels.size(), [votels](std::size_t i) { return votels[i].at; },
      [votels](std::size_t i) { return votels[i].kernel; });
}

namespace {

// The positions of a contiguous array, which bin_votels() bins a block at a time.
struct PointsAt {
  const Point* points;
  Point operator()(std::size_t i) const { return points[i]; }
};

}  // namespace

void Ensemble::assign(std::span<const Point> votels) {
  assign_votels<true>(votels.size(), PointsAt{votels.data()},
                      [](std::size_t) { return default_kernel; });
}

// One pass: check every votel, remember its fine bin and count it there (the histogram that the
// common single-kernel case convolves directly, and from which the cell counts follow). This is
// the only per-votel work of a recomputation, so it reads each position once, writes one bin
// index and touches nothing else per votel.
template <bool kOneKernel, typename Bin, typename At, typename KernelOf>
void Ensemble::bin_votels(std::size_t count, At at, KernelOf kernel_of, Bin* bins,
                          std::vector<std::size_t>& per_kernel) {
  const int fine_cols = grid_.cols * grid_.subcell;
  std::uint32_t* const histogram = fine_counts_.data();
  if constexpr (std::is_same_v<At, PointsAt>) {
    // Positions alone (one shape): the bins a block at a time in vector registers, then the
    // histogram from the bins (detail::fine_bins gives CellLocator's bins exactly).
    const detail::BinScale scale{grid_.width,
                                 grid_.height,
                                 grid_.fine_per_unit_x(),
                                 grid_.fine_per_unit_y(),
                                 fine_cols,
                                 grid_.rows * grid_.subcell};
    if (const std::size_t off = detail::fine_bins(at.points, count, scale, bins); off != count) {
      std::fill(counts_.begin(), counts_.end(), 0);
      throw std::invalid_argument(off_image(at(off), grid_));
    }
    if constexpr (std::is_same_v<Bin, std::uint16_t>) {
      detail::count_bins(bins, count, histogram);
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        ++histogram[bins[i]];
      }
    }
    per_kernel[kernel_of(0)] = count;
    return;
  }
  const CellLocator locate(grid_);
  for (std::size_t i = 0; i < count; ++i) {
    const Point p = at(i);
    if (!grid_.contains(p)) {
      std::fill(counts_.begin(), counts_.end(), 0);
      throw std::invalid_argument(off_image(p, grid_));
    }
    if constexpr (!kOneKernel) {
      const KernelId kernel = kernel_of(i);
      if (kernel >= kernels_.size() || !kernels_[kernel]) {
        std::fill(counts_.begin(), counts_.end(), 0);
        kernel_ref(kernel);  // throws, naming the id
      }
      ++per_kernel[kernel];
    }
    const auto fine = static_cast<Bin>(locate.fine_row(p.y) * fine_cols + locate.fine_col(p.x));
    bins[i] = fine;
    ++histogram[fine];
  }
  if constexpr (kOneKernel) {
    per_kernel[kernel_of(0)] = count;
  }
}

template <bool kOneKernel, typename At, typename KernelOf>
void Ensemble::assign_votels(std::size_t count, At at, KernelOf kernel_of) {
  // Empty the grid but keep every kernel: the caller has just interned the ones these votels use.
  reset_votes();
  for (auto& k : kernels_) {
    if (k) {
      k->users = 0;
    }
  }
  const int s = grid_.subcell;
  const int fine_cols = grid_.cols * s;
  fine_counts_.assign(static_cast<std::size_t>(grid_.cells()) * s * s, 0);
  narrow_bins_ = fine_counts_.size() <= (std::size_t{1} << 16);
  // Every entry of the bin buffers is written below, so they are not zero-filled.
  std::vector<std::size_t> per_kernel(kernels_.size(), 0);
  if (narrow_bins_) {
    if (narrow_capacity_ < count) {
      narrow_fine_of_.reset(new std::uint16_t[count]);
      narrow_capacity_ = count;
    }
    bin_votels<kOneKernel>(count, at, kernel_of, narrow_fine_of_.get(), per_kernel);
  } else {
    if (fine_of_capacity_ < count) {
      fine_of_.reset(new std::uint32_t[count]);
      fine_of_capacity_ = count;
    }
    bin_votels<kOneKernel>(count, at, kernel_of, fine_of_.get(), per_kernel);
  }
  const auto fine_of = [this](std::size_t i) -> std::uint32_t {
    return narrow_bins_ ? narrow_fine_of_[i] : fine_of_[i];
  };
  // Votels per cell, from the fine histogram (which every kernel's pass below may overwrite).
  if (s == 1) {
    std::copy(fine_counts_.begin(), fine_counts_.end(), counts_.begin());
  } else {
    for (std::size_t fine = 0; fine < fine_counts_.size(); ++fine) {
      const std::size_t fx = fine % fine_cols;
      const std::size_t fy = fine / fine_cols;
      counts_[fy / s * grid_.cols + fx / s] += static_cast<std::int32_t>(fine_counts_[fine]);
    }
  }
  const auto used =
      std::count_if(per_kernel.begin(), per_kernel.end(), [](std::size_t n) { return n != 0; });

  // With several kernels, group the votels' fine bins by kernel (a counting sort).
  std::vector<std::size_t> start(per_kernel.size() + 1, 0);
  for (std::size_t id = 0; id < per_kernel.size(); ++id) {
    start[id + 1] = start[id] + per_kernel[id];
  }
  if (used > 1) {
    grouped_.resize(count);
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < count; ++i) {
      grouped_[next[kernel_of(i)]++] = fine_of(i);
    }
  }
  // Calls fn with the fine bin of every votel of kernel `id`.
  const auto for_each_bin = [&](std::size_t id, auto fn) {
    if (used > 1) {
      for (std::size_t j = start[id]; j < start[id + 1]; ++j) {
        fn(grouped_[j]);
      }
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        fn(fine_of(i));
      }
    }
  };
  const double fine_cells = static_cast<double>(fine_counts_.size());
  for (std::size_t id = 0; id < per_kernel.size(); ++id) {
    const std::size_t n = per_kernel[id];
    if (n == 0) {
      continue;
    }
    detail::Kernel& k = *kernels_[id];
    k.users = n;
    // Choose the cheaper of adding one patch per votel and binning then convolving; both compute
    // the same sum, so the choice never changes the answer beyond rounding.
    const double per_votel = static_cast<double>(n) * k.width() * k.height();
    bool binned = false;
    if (k.separable()) {
      const double rows = static_cast<double>(grid_.rows) * s;
      binned = per_votel > rows * s * grid_.cols * k.width() + rows * grid_.cols * k.height();
    } else {
      binned = static_cast<double>(n) * 4 >= fine_cells;
    }
    if (!binned) {
      for_each_bin(id, [&](std::uint32_t fine) {
        const int fx = static_cast<int>(fine % fine_cols);
        const int fy = static_cast<int>(fine / fine_cols);
        k.splat(mass_.data(), fx, fy, k.inv_norm(fx, fy));
      });
      continue;
    }
    if (used > 1) {  // the shared histogram holds every kernel's votels: count this one's alone
      fine_counts_.assign(fine_counts_.size(), 0);
      for_each_bin(id, [&](std::uint32_t fine) { ++fine_counts_[fine]; });
    }
    if (k.separable()) {
      convolve_separable(k);
    } else {
      accumulate_binned(k);
    }
  }
  votes_ = count;
  assigned_ = count;
  for (std::size_t id = 0; id < kernels_.size(); ++id) {
    if (kernels_[id]) {
      release_if_unused(static_cast<KernelId>(id));
    }
  }
}

void Ensemble::accumulate_binned(const detail::Kernel& k) {
  const int fine_cols = grid_.cols * grid_.subcell;
  const int fine_rows = grid_.rows * grid_.subcell;
  for (int fy = 0; fy < fine_rows; ++fy) {
    for (int fx = 0; fx < fine_cols; ++fx) {
      if (const std::uint32_t c = fine_counts_[static_cast<std::size_t>(fy) * fine_cols + fx]) {
        k.splat(mass_.data(), fx, fy, c * k.inv_norm(fx, fy));
      }
    }
  }
}

// The seed's "add n 2D arrays" done once per fine bin instead of once per votel: bin the votels,
// weight each bin by its truncation factor, then convolve with the x profile along rows and the
// y profile along columns. Cost O(n + m*K), independent of how many votels share a bin.
//
// Both passes keep a block of kBlock outputs in registers and run over the kernel's taps inside,
// instead of adding one scaled row per tap to memory (detail::convolve_row, detail::sum_rows, at
// the widest vector width the processor has). Every output still receives the same
// products in the same order (taps ascending along x; source rows ascending along y), and the
// zeros padding the rows only add +0 to non-negative sums, so the result is bit for bit that of
// the row-by-row formulation (tests/sdv/golden_analysis_test.cpp pins it).
void Ensemble::convolve_separable(const detail::Kernel& k) {
  constexpr int kBlock = detail::kConvolutionBlock;
  const int s = grid_.subcell;
  const int cols = grid_.cols;
  const int rows = grid_.rows;
  const int fine_cols = cols * s;
  const int fine_rows = rows * s;
  const int rx = k.radius_x();
  const int ry = k.radius_y();
  const int padded_cols = (cols + kBlock - 1) / kBlock * kBlock;  // a row of pass_x_
  row_used_.assign(static_cast<std::size_t>(fine_rows), 0);
  for (int fy = 0; fy < fine_rows; ++fy) {
    const std::uint32_t* counts = &fine_counts_[static_cast<std::size_t>(fy) * fine_cols];
    row_used_[fy] = std::any_of(counts, counts + fine_cols, [](std::uint32_t c) { return c != 0; });
  }
  inv_norm_x_.resize(static_cast<std::size_t>(fine_cols));
  for (int fx = 0; fx < fine_cols; ++fx) {
    inv_norm_x_[fx] = k.inv_norm_x(fx);
  }

  // Pass along x: for every used fine row, each phase's weights (count / Z_x) convolved with
  // that phase's x profile, summed into one row of cells: out[i] = sum_d g[d] w[i - d] over the
  // offsets d = -rx .. rx ascending. The weights sit in a row padded with rx zeros before and
  // enough after for whole blocks, at w_pad[rx + p].
  const std::size_t padded_weights = static_cast<std::size_t>(padded_cols + 2 * rx);
  fine_weights_.assign(padded_weights, 0.0);
  double* const w_pad = fine_weights_.data();
  pass_x_.resize(static_cast<std::size_t>(fine_rows) * padded_cols);
  for (int fy = 0; fy < fine_rows; ++fy) {
    if (!row_used_[fy]) {
      continue;
    }
    const std::uint32_t* counts = &fine_counts_[static_cast<std::size_t>(fy) * fine_cols];
    double* out = &pass_x_[static_cast<std::size_t>(fy) * padded_cols];
    std::fill(out, out + padded_cols, 0.0);
    for (int phase = 0; phase < s; ++phase) {
      bool any = false;
      // Without a branch on the count (an empty bin's weight is 0 * a finite factor, +0.0, as
      // it always was): the counts of a sparse row are as good as random.
      std::uint32_t seen = 0;
      for (int p = 0; p < cols; ++p) {
        const std::uint32_t c = counts[p * s + phase];
        w_pad[rx + p] = static_cast<double>(c) * inv_norm_x_[p * s + phase];
        seen |= c;
      }
      any = seen != 0;
      if (!any) {
        continue;
      }
      detail::convolve_row(out, padded_cols, w_pad, k.profile_x(phase) + rx, rx);
    }
  }

  // Pass along y: cell row r receives, from every used fine row fy within the y profile's reach,
  // (Z_y(fy)^-1 g_y[r - fy / s]) times that row, in increasing fy. The coefficients of a row are
  // gathered first, then each block of columns is summed in registers.
  coefficients_.clear();
  for (int r = 0; r < rows; ++r) {
    coefficients_.clear();
    const int fy0 = std::max(0, (r - ry) * s);
    const int fy1 = std::min(fine_rows - 1, (r + ry) * s + s - 1);
    for (int fy = fy0; fy <= fy1; ++fy) {
      if (row_used_[fy]) {
        const double* g = k.profile_y(fy % s) + ry;
        coefficients_.push_back({k.inv_norm_y(fy) * g[r - fy / s],
                                 &pass_x_[static_cast<std::size_t>(fy) * padded_cols]});
      }
    }
    if (coefficients_.empty()) {
      continue;
    }
    detail::sum_rows(&mass_[static_cast<std::size_t>(r) * cols], cols, coefficients_.data(),
                     coefficients_.size());
  }
}

void Ensemble::lookup_assigned(std::span<const std::uint8_t> per_cell,
                               std::span<std::uint8_t> out) const {
  if (assigned_ != votes_) {
    throw std::logic_error("lookup_assigned: the ensemble changed since the last assign()");
  }
  if (per_cell.size() != static_cast<std::size_t>(grid_.cells()) || out.size() != assigned_) {
    throw std::invalid_argument("lookup_assigned: one entry per cell and one per votel expected");
  }
  const std::uint8_t* table = per_cell.data();
  std::uint8_t* to = out.data();
  const auto s = static_cast<std::uint32_t>(grid_.subcell);
  const auto fine_cols = static_cast<std::uint32_t>(grid_.cols) * s;
  const auto cell_of = [&](std::uint32_t fine) {
    return s == 1 ? fine
                  : fine / fine_cols / s * static_cast<std::uint32_t>(grid_.cols) +
                        fine % fine_cols / s;
  };
  if (narrow_bins_) {
    const std::uint16_t* bins = narrow_fine_of_.get();
    if (s == 1) {
      for (std::size_t i = 0; i < assigned_; ++i) {
        to[i] = table[bins[i]];
      }
    } else {
      for (std::size_t i = 0; i < assigned_; ++i) {
        to[i] = table[cell_of(bins[i])];
      }
    }
    return;
  }
  for (std::size_t i = 0; i < assigned_; ++i) {
    to[i] = table[cell_of(fine_of_[i])];
  }
}

double Ensemble::density(int col, int row) const {
  if (votes_ == 0) {
    return 0.0;
  }
  return mass_[static_cast<std::size_t>(row) * grid_.cols + col] /
         (static_cast<double>(votes_) * grid_.cell_area());
}

}  // namespace rapteam::sdv

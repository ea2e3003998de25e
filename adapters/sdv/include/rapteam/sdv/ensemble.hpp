// The ensemble interest function of one voting image on the grid (seed 001 VI.A.2, seed 000 IV).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include <rapteam/sdv/covariance.hpp>
#include <rapteam/sdv/image_grid.hpp>
#include <rapteam/sdv/kernel_options.hpp>

namespace rapteam::sdv {

namespace detail {
class Kernel;
}

/// Identifies one voter interest function shape (a covariance) within an Ensemble.
using KernelId = std::uint32_t;

/// One votel as the ensemble sees it: where it is and which interest function shape it carries.
struct Placement {
  Point at;
  KernelId kernel = 0;
};

/// The sum of the voter interest functions of the current votels, kept as the mass each places
/// in every grid cell, plus the number of votels in every cell.
///
/// Each voter interest function is a bivariate normal N(votel, Sigma) truncated to the image and
/// normalised to unit volume over it (seed 001 VI.A.1), discretised as the mass it places in each
/// cell, with its mean at the centre of the (sub-)cell holding the votel (ImageGrid::subcell) and
/// its support cut at KernelOptions::support_sigmas. The ensemble interest function f_k is their
/// mean, so mass()[c] / (votes() * cell_area) is its density in cell c.
///
/// assign() recomputes from scratch in O(n + m*K) for n votels, m cells and K cells of support;
/// add(), remove() and move() update in O(K^2) without touching the other votels. Both give the
/// same grid up to floating-point rounding.
/// Most distinct voter interest-function shapes (covariances) an Ensemble holds at once, and the
/// most memory their tables may take together. Each shape costs a pass over the grid and its own
/// tables (up to 2 MB separable, 16 MB correlated), so that without these bounds 20,000 votes
/// with 20,000 sigmas on a 2048 grid take gigabytes and half a minute (docs/sdv.md, "Memory
/// budget"). A shape no votel uses any more is freed and no longer counts.
inline constexpr std::size_t kMaxShapes = 256;
inline constexpr std::size_t kMaxShapeBytes = std::size_t{256} << 20;

class Ensemble {
 public:
  /// `default_covariance` is the shape behind kernel 0 (default_kernel). Throws
  /// std::invalid_argument when the grid or the covariance is unusable.
  Ensemble(const ImageGrid& grid, const Covariance& default_covariance, KernelOptions options = {});
  ~Ensemble();
  Ensemble(Ensemble&&) noexcept;
  Ensemble& operator=(Ensemble&&) noexcept;
  Ensemble(const Ensemble&) = delete;
  Ensemble& operator=(const Ensemble&) = delete;

  static constexpr KernelId default_kernel = 0;

  /// Empties the ensemble and makes it what Ensemble(grid, default_covariance, options) would
  /// be, keeping the memory of its buffers (the grid, the counts, assign()'s working memory), so
  /// that an analysis after another on the same grid allocates nothing. Throws
  /// std::invalid_argument, leaving the ensemble unchanged, for what the constructor refuses.
  void reset(const ImageGrid& grid, const Covariance& default_covariance,
             KernelOptions options = {});
  /// Allocates and writes once all the working memory that assign() of up to `votels` votels
  /// with the default kernel needs (bins, histogram, convolution rows), so that such an assign()
  /// allocates nothing and finds its buffers faulted in. Changes no result.
  void reserve(std::size_t votels);

  /// The kernel for a covariance, building it on first use; the same covariance always gives the
  /// same id while any votel uses it. Throws std::invalid_argument for an unusable covariance,
  /// and for a new one beyond kMaxShapes shapes or kMaxShapeBytes of tables.
  KernelId kernel(const Covariance& covariance);
  /// The covariance behind a kernel id.
  [[nodiscard]] const Covariance& covariance(KernelId kernel) const;

  /// Adds one votel's interest function. Throws std::invalid_argument if `at` is off the image.
  void add(Placement votel);
  /// Removes a votel added earlier with exactly this placement.
  void remove(Placement votel);
  /// A voter's votel moves (or changes shape): remove `from`, add `to`.
  void move(Placement from, Placement to);
  /// Replaces everything by these votels: the full O(n + m*K) recomputation. Throws
  /// std::invalid_argument (leaving the ensemble empty) if a votel is off the image.
  void assign(std::span<const Placement> votels);
  /// The same for votels that all carry the default kernel (the command's common case): reads
  /// only their positions.
  void assign(std::span<const Point> votels);
  /// For each votel of the last assign(), in its order, the entry of `per_cell` (one per grid
  /// cell, row-major) at the votel's cell: out[i] = per_cell[cell of votel i], from the bins the
  /// recomputation found (no second pass over the positions). Throws std::logic_error if the
  /// ensemble changed since, or std::invalid_argument if a span has the wrong size.
  void lookup_assigned(std::span<const std::uint8_t> per_cell, std::span<std::uint8_t> out) const;
  /// Removes every votel.
  void clear();

  [[nodiscard]] const ImageGrid& grid() const { return grid_; }
  /// Number of votels n.
  [[nodiscard]] std::size_t votes() const { return votes_; }
  /// Mass of all voter interest functions per cell, row-major (row * cols + col); sums to votes().
  [[nodiscard]] std::span<const double> mass() const { return mass_; }
  /// Votels per cell, row-major.
  [[nodiscard]] std::span<const std::int32_t> counts() const { return counts_; }
  /// Density of the ensemble interest function f_k in a cell, per unit image area; 0 when empty.
  [[nodiscard]] double density(int col, int row) const;

 private:
  detail::Kernel& kernel_ref(KernelId id) const;
  void place(Placement votel, double sign);
  void release_if_unused(KernelId id);
  // Add the votels counted in fine_counts_ with kernel k: separable convolution, or one patch
  // per occupied fine bin for a correlated kernel.
  void convolve_separable(const detail::Kernel& k);
  void accumulate_binned(const detail::Kernel& k);
  // assign() for n votels whose position and kernel id come from at(i) and kernel_of(i).
  template <bool kOneKernel, typename Bin, typename At, typename KernelOf>
  void bin_votels(std::size_t n, At at, KernelOf kernel_of, Bin* bins,
                  std::vector<std::size_t>& per_kernel);
  template <bool kOneKernel, typename At, typename KernelOf>
  void assign_votels(std::size_t n, At at, KernelOf kernel_of);
  void reset_votes();

  ImageGrid grid_;
  KernelOptions options_;
  std::vector<std::unique_ptr<detail::Kernel>> kernels_;  // index = KernelId; null when freed
  std::map<std::tuple<double, double, double>, KernelId> by_covariance_;
  std::size_t shape_bytes_ = 0;  // kernel tables held by the live kernels (by_covariance_.size())
  std::vector<double> mass_;
  std::vector<std::int32_t> counts_;
  std::size_t votes_ = 0;
  // Scratch space of assign(), kept to avoid reallocating on every recomputation.
  std::vector<double> fine_weights_, pass_x_, inv_norm_x_;
  std::vector<std::uint32_t> fine_counts_, grouped_;
  // Fine bin per votel of the last assign(), 16 bits wide when the fine grid has at most 2^16
  // bins (the seed's 160 x 160 has 25,600), else 32; not value-initialised, since every entry is
  // written. assigned_ votels are valid.
  std::unique_ptr<std::uint16_t[]> narrow_fine_of_;
  std::unique_ptr<std::uint32_t[]> fine_of_;
  std::size_t narrow_capacity_ = 0, fine_of_capacity_ = 0, assigned_ = 0;
  bool narrow_bins_ = false;
  std::vector<char> row_used_;
  std::vector<std::pair<double, const double*>> coefficients_;  // y pass: one output row's terms
};

}  // namespace rapteam::sdv

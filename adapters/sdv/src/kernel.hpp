// One voter interest function shape (one covariance) discretised on the grid, for every sub-cell
// position of its mean. Shared by every voter with that covariance, which is what lets a full
// recomputation bin the votes and convolve once instead of adding one array per voter.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <rapteam/sdv/covariance.hpp>
#include <rapteam/sdv/image_grid.hpp>
#include <rapteam/sdv/kernel_options.hpp>

namespace rapteam::sdv::detail {

/// Largest total size of a correlated kernel's patches (all sub-cell phases), in cells.
inline constexpr long long kMaxCorrelatedPatchCells = 1LL << 20;

/// The bytes of the tables a Kernel for `covariance` holds on `grid` (profiles and prefix sums,
/// or patches and summed-area tables), computed without building it.
[[nodiscard]] std::size_t kernel_table_bytes(const ImageGrid& grid, const Covariance& covariance,
                                             const KernelOptions& options);
/// Why no Kernel can be built for `covariance` on `grid` (a correlated shape whose patches
/// exceed kMaxCorrelatedPatchCells), or an empty string. The covariance itself must be usable
/// (covariance_problem() empty).
[[nodiscard]] std::string kernel_problem(const ImageGrid& grid, const Covariance& covariance,
                                         const KernelOptions& options);

class Kernel {
 public:
  Kernel(const ImageGrid& grid, const Covariance& covariance, const KernelOptions& options);

  [[nodiscard]] const Covariance& covariance() const { return covariance_; }
  [[nodiscard]] bool separable() const { return separable_; }
  [[nodiscard]] int radius_x() const { return rx_; }
  [[nodiscard]] int radius_y() const { return ry_; }
  [[nodiscard]] int width() const { return 2 * rx_ + 1; }
  [[nodiscard]] int height() const { return 2 * ry_ + 1; }

  /// Separable kernels: the cell masses along x for sub-cell phase `phase` (width() values, for
  /// cell offsets -rx .. rx), and 1 / (their sum over the cells inside the image) for a mean in
  /// fine column `fine_col`. The same along y.
  [[nodiscard]] const double* profile_x(int phase) const { return &gx_[phase * width()]; }
  [[nodiscard]] const double* profile_y(int phase) const { return &gy_[phase * height()]; }
  [[nodiscard]] double inv_norm_x(int fine_col) const {
    return inv_axis_norm(prefix_x_, rx_, cols_, fine_col);
  }
  [[nodiscard]] double inv_norm_y(int fine_row) const {
    return inv_axis_norm(prefix_y_, ry_, rows_, fine_row);
  }

  /// 1 / (mass of the voter interest function inside the image) for a mean in this fine bin: the
  /// factor that makes its truncated interest function integrate to one over the image.
  [[nodiscard]] double inv_norm(int fine_col, int fine_row) const;

  /// Adds `scale` times the unnormalised voter interest function with its mean in fine bin
  /// (fine_col, fine_row) to the row-major grid `cells`, clipped to the image.
  void splat(double* cells, int fine_col, int fine_row, double scale) const;

  /// kernel_table_bytes() of this kernel.
  [[nodiscard]] std::size_t table_bytes() const {
    return (gx_.size() + gy_.size() + prefix_x_.size() + prefix_y_.size() + g2_.size() +
            sat_.size()) *
           sizeof(double);
  }

  /// Votes currently placed with this kernel; a kernel nobody uses is freed.
  std::uint64_t users = 0;

 private:
  [[nodiscard]] const double* patch(int phase_x, int phase_y) const {
    return &g2_[(phase_y * subcell_ + phase_x) * width() * height()];
  }
  [[nodiscard]] double inv_axis_norm(const std::vector<double>& prefix, int radius, int cells,
                                     int fine) const;
  [[nodiscard]] double patch_sum(int phase_x, int phase_y, int k0x, int k1x, int k0y,
                                 int k1y) const;

  Covariance covariance_;
  bool separable_;
  int cols_, rows_, subcell_;
  int rx_ = 0, ry_ = 0;
  std::vector<double> gx_, gy_, prefix_x_, prefix_y_;  // separable: profiles, prefix sums
  std::vector<double> g2_, sat_;                       // correlated: patches and summed-area tables
};

}  // namespace rapteam::sdv::detail
